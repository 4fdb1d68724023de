// vivid's controls, found by name (VIDIOC_QUERYCTRL with V4L2_CTRL_FLAG_NEXT_CTRL,
// VIDIOC_QUERYMENU) rather than by vivid's private control ids, and set with
// VIDIOC_S_CTRL through a node of their own, which is closed again: vivid
// brings its nodes back after a "Disconnect" only once the last user closes.
#pragma once

#include <cstdint>
#include <string>

namespace facet::board {

// Sets the menu control `control` of the capture node `path` to the item named
// `item` ("OSD Text Mode", "None"); "" on success, else why not.
std::string set_menu_control(const std::string& path, const std::string& control, const std::string& item);
// Presses the button control `control` ("Disconnect"); "" on success, else why not.
std::string press_button_control(const std::string& path, const std::string& control);

}  // namespace facet::board
