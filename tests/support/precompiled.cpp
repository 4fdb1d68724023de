// The one source of facet_test_pch, the target whose precompiled header every
// test target reuses (tests/support/CMakeLists.txt): the header is built with
// this file's flags, and CMake needs a source to build it from.
