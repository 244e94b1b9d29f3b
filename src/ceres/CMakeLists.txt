# conga::ceres — the Ceres back-end of conga/optim (header-only: include/conga/optim/ceres.hpp).
# An INTERFACE target that adds Ceres (Debian: libceres-dev, 2.1) to conga::conga; consumers
# that only use conga's own solver never need Ceres.
find_package(Ceres 2.1 QUIET)
if(NOT Ceres_FOUND OR NOT TARGET Ceres::ceres)
  message(STATUS "conga: Ceres not found; the conga::ceres component is not built")
  return()
endif()

add_library(conga_ceres INTERFACE)
add_library(conga::ceres ALIAS conga_ceres)
set_target_properties(conga_ceres PROPERTIES EXPORT_NAME ceres)
target_link_libraries(conga_ceres INTERFACE conga::conga Ceres::ceres)

set(CONGA_EXPORTED_TARGETS ${CONGA_EXPORTED_TARGETS} conga_ceres PARENT_SCOPE)
