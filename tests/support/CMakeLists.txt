# Shared test helpers: matchers and builders used across modules' tests.
add_library(autocolor_test_support INTERFACE)
add_library(autocolor::test_support ALIAS autocolor_test_support)
target_include_directories(autocolor_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(autocolor_test_support INTERFACE GTest::gtest GTest::gmock)
