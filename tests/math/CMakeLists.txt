# Math tests. math_exact_tests covers fixed.h and fixed_vec.h, whose results are
# exact integers, and the recorded bits of the float setup math: the same bits on
# every CPU (bitexact). math_tests checks the float trig and transforms against
# double and GLM within stated tolerances, and real.h in whichever build this is
# (float, or FACET_FIXED_POINT).
facet_add_test(math_exact_tests
  SOURCES fixed_test.cpp fixed_vec_test.cpp determinism_test.cpp saturate_test.cpp
  LIBS facet::runtime
  LABELS math bitexact
  UNITY_SKIP fixed_vec_test.cpp)
facet_add_test(math_tests
  SOURCES trig_test.cpp transform_test.cpp real_test.cpp
  LIBS facet::runtime
  LABELS math)
