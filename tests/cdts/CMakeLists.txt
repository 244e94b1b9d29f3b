# One test executable per CDTS header (tests mirror include/conga/cdts/).
foreach(name jacobian_products relative_motor absolute_motor cooperative_pointpair dual_arm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}_test.cpp)
    conga_add_test(cdts_${name}_test SOURCES ${name}_test.cpp)
  endif()
endforeach()
