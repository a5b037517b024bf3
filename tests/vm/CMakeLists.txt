add_executable(vm_tests
  builtins_test.cpp
  control_test.cpp
  extensions_test.cpp
  legacy_sl_test.cpp
  lights_test.cpp
  profile_hints_test.cpp
)
target_link_libraries(vm_tests PRIVATE slvm_vm slvm_compiler GTest::gtest_main)
target_compile_definitions(vm_tests PRIVATE REYES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(vm_tests DISCOVERY_TIMEOUT 60)

# The shader-profile report (HTML page and terminal summary) on hand-built profiles.
add_executable(vm_profile_report_test profile_report_test.cpp)
target_link_libraries(vm_profile_report_test PRIVATE slvm_vm GTest::gtest_main)
gtest_discover_tests(vm_profile_report_test DISCOVERY_TIMEOUT 60)
