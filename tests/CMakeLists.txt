add_executable(stemcut_tests
  test_main.cpp)
target_link_libraries(stemcut_tests PRIVATE stemcut_app stemcut_machine Catch2::Catch2)
catch_discover_tests(stemcut_tests)
