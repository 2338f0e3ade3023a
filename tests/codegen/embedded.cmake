# The embedded side of the code generator (docs/codegen.md, "Embedded targets"), included from the
# codegen block of tests/CMakeLists.txt: the generated K_P run on an emulated ARM core
# (arm-linux-gnueabihf-gcc -static, qemu-arm-static; a missing tool is a skip) and the C F-PID
# channel of examples/embedded against robot::PidChannel with robot::FuzzyGainScheduler.
find_program(FUZZYTRACK_ARM_LINUX_CC arm-linux-gnueabihf-gcc)
find_program(FUZZYTRACK_QEMU_ARM NAMES qemu-arm-static qemu-arm)
foreach(var FUZZYTRACK_ARM_LINUX_CC FUZZYTRACK_QEMU_ARM)
  if(NOT ${var})
    set(${var} "")
  endif()
endforeach()
set(codegen_embedded_sources ${CMAKE_CURRENT_SOURCE_DIR}/codegen/embedded/test_arm_qemu.cpp)
if(FUZZYTRACK_BUILD_ROBOT)
  list(APPEND codegen_embedded_sources ${CMAKE_CURRENT_SOURCE_DIR}/codegen/embedded/test_fpid.cpp)
endif()
add_executable(codegen_embedded_tests main.cpp ${codegen_embedded_sources})
target_link_libraries(codegen_embedded_tests PRIVATE fuzzy::fuzzy Catch2::Catch2 fuzzytrack_warnings)
if(FUZZYTRACK_BUILD_ROBOT)
  target_link_libraries(codegen_embedded_tests PRIVATE robot::robot)
endif()
target_compile_definitions(codegen_embedded_tests PRIVATE FUZZYTRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           FUZZYTRACK_CC="${FUZZYTRACK_CC_PROGRAM}" FUZZYTRACK_CLANG="${FUZZYTRACK_CLANG_PROGRAM}"
                           FUZZYTRACK_ARM_LINUX_CC="${FUZZYTRACK_ARM_LINUX_CC}"
                           FUZZYTRACK_QEMU_ARM="${FUZZYTRACK_QEMU_ARM}"
                           FUZZYTRACK_CODEGEN_WORK="${CMAKE_CURRENT_BINARY_DIR}/codegen-embedded-work")
catch_discover_tests(codegen_embedded_tests TEST_PREFIX "codegen:" PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: ")
