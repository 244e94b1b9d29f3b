# conga::mujoco — MuJoCo as a second plant of conga/sim (docs/mujoco.md): the dual-Panda scene
# generated as MJCF from conga's own robot description, a model wrapper that turns compile
# errors into exceptions, and MujocoPlant (the sim::Plant interface on MuJoCo).
#
# Needs MuJoCo's C library and headers (Debian 12: libmujoco-dev, 2.2.2). We link the library by
# its plain path instead of MuJoCo's imported target: Debian's mujocoConfig.cmake puts
# /usr/include/libqhull_r/ into the target's include directories, which CMake rejects when
# libqhull-dev is absent, and conga never includes a qhull header.
find_path(CONGA_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(CONGA_MUJOCO_LIBRARY NAMES mujoco)
if(NOT CONGA_MUJOCO_INCLUDE_DIR OR NOT CONGA_MUJOCO_LIBRARY)
  message(STATUS "conga: MuJoCo not found (mujoco/mujoco.h and libmujoco; Debian: libmujoco-dev), "
                 "component mujoco is not built")
  return()
endif()
file(STRINGS ${CONGA_MUJOCO_INCLUDE_DIR}/mujoco/mujoco.h CONGA_MUJOCO_VERSION_LINE
     REGEX "^#define mjVERSION_HEADER [0-9]+")
string(REGEX REPLACE "^#define mjVERSION_HEADER ([0-9]+).*" "\\1" CONGA_MUJOCO_VERSION
       "${CONGA_MUJOCO_VERSION_LINE}")
if(NOT CONGA_MUJOCO_VERSION OR CONGA_MUJOCO_VERSION LESS 222)
  message(STATUS "conga: MuJoCo ${CONGA_MUJOCO_VERSION} is older than 2.2.2 (mjVERSION_HEADER 222), "
                 "component mujoco is not built")
  return()
endif()

add_library(conga_mujoco
    mjcf.cpp
    model.cpp
    mujoco_plant.cpp)
add_library(conga::mujoco ALIAS conga_mujoco)
set_target_properties(conga_mujoco PROPERTIES EXPORT_NAME mujoco POSITION_INDEPENDENT_CODE ON)
# Public: <conga/mujoco/model.hpp> hands out mjModel/mjData, so users include <mujoco/mujoco.h>.
target_include_directories(conga_mujoco SYSTEM PUBLIC $<BUILD_INTERFACE:${CONGA_MUJOCO_INCLUDE_DIR}>)
target_link_libraries(conga_mujoco PUBLIC conga::sim ${CONGA_MUJOCO_LIBRARY})
conga_target_warnings(conga_mujoco)
message(STATUS "conga: mujoco component with MuJoCo ${CONGA_MUJOCO_VERSION} (${CONGA_MUJOCO_LIBRARY})")

set(CONGA_EXPORTED_TARGETS ${CONGA_EXPORTED_TARGETS} conga_mujoco PARENT_SCOPE)
