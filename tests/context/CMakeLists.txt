# The headless contexts' choices that need no GL: the EGL display order over faked device lists.
add_executable(context_tests egl_device_order_test.cpp)
target_link_libraries(context_tests PRIVATE hfsketch_host GTest::gtest_main hfsketch_warnings)
gtest_discover_tests(context_tests TEST_PREFIX "context." DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)
