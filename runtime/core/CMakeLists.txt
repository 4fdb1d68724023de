target_sources(facet_runtime PRIVATE error.cpp check.cpp)
