add_executable(vm_bench vm_bench.cpp)
target_link_libraries(vm_bench PRIVATE slvm_vm slvm_compiler benchmark::benchmark)
target_compile_definitions(vm_bench PRIVATE REYES_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The hand-written baseline is compiled with the interpreter's own flags
# (slvm/vm/CMakeLists.txt), so the ratio compares code, not compiler options.
target_compile_options(vm_bench PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3> -fno-math-errno -fno-trapping-math)
