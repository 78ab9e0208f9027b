# Unit tests (GoogleTest) and end-to-end CLI tests, all run by CTest.
find_package(GTest CONFIG QUIET)
if(NOT GTest_FOUND)
  message(FATAL_ERROR "aquasim tests need GoogleTest: apt-get install libgtest-dev")
endif()
