# facet::null: records what it is given, draws nothing.
add_library(facet_null null_backend.cpp)
add_library(facet::null ALIAS facet_null)
set_target_properties(facet_null PROPERTIES EXPORT_NAME null OUTPUT_NAME facet_null)
facet_target_options(facet_null)
target_link_libraries(facet_null PUBLIC facet::runtime)
