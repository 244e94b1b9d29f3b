# libFuzzer target for the URDF loader (configure with CC=clang CXX=clang++ -DCONGA_FUZZ=ON).
# Included from src/urdf/CMakeLists.txt, so the urdfdom targets and CONGA_URDF_SOURCES are in
# scope. The loader's sources are compiled again here with coverage and sanitizer
# instrumentation, so that conga_urdf itself stays uninstrumented. See docs/urdf.md.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "conga: CONGA_FUZZ needs clang (libFuzzer); the fuzz targets are not built. "
                  "Configure a separate build directory with CC=clang CXX=clang++.")
  return()
endif()

set(CONGA_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
                     -fno-omit-frame-pointer -g)

add_executable(conga_urdf_fuzz urdf_fuzz.cpp ${CONGA_URDF_SOURCES})
target_link_libraries(conga_urdf_fuzz
    PRIVATE conga::conga urdfdom::urdfdom_model console_bridge::console_bridge)
target_compile_options(conga_urdf_fuzz PRIVATE ${CONGA_FUZZ_FLAGS})
target_link_options(conga_urdf_fuzz PRIVATE ${CONGA_FUZZ_FLAGS})
conga_target_warnings(conga_urdf_fuzz)
