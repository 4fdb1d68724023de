# embed-rgb565: facet rendering into an application-owned RGB565 framebuffer.
add_executable(embed-rgb565 main.cpp)
facet_target_options(embed-rgb565)
target_link_libraries(embed-rgb565 PRIVATE facet::soft facet::png)
