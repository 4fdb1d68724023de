// The one source of facet_cli_pch, the target whose precompiled header (CLI11)
// the tools reuse (apps/common/CMakeLists.txt): CMake needs a source to build it
// from, with the tools' flags.
