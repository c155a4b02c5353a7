autocolor_test(learning_test
  SOURCES structure_view_test.cpp sample_extraction_test.cpp
  DEPS autocolor::learning)
