# Component conga::render: off-screen GL 3.3 core rendering (OSMesa, EGL surfaceless), PNG output
# and golden-image comparison. Built only when OSMesa and libpng are found; EGL is optional.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CONGA_OSMESA QUIET osmesa)
  pkg_check_modules(CONGA_EGL QUIET egl)
endif()
find_package(PNG QUIET)

if(NOT CONGA_OSMESA_FOUND)
  message(STATUS "conga: OSMesa not found (pkg-config osmesa; Debian: libosmesa6-dev), "
                 "component render is not built")
  return()
endif()
if(NOT PNG_FOUND)
  message(STATUS "conga: libpng not found (Debian: libpng-dev), component render is not built")
  return()
endif()
find_path(CONGA_GLCOREARB_DIR GL/glcorearb.h HINTS ${CONGA_OSMESA_INCLUDE_DIRS})
if(NOT CONGA_GLCOREARB_DIR)
  message(STATUS "conga: GL/glcorearb.h not found (Debian: libgl-dev), component render is not built")
  return()
endif()

add_library(conga_render
    camera.cpp
    compare.cpp
    context.cpp
    context_osmesa.cpp
    context_egl.cpp
    gl_api.cpp
    image.cpp
    meshes.cpp
    panda_geometry.cpp
    renderer.cpp
    scene.cpp
    scene_algebra.cpp)
add_library(conga::render ALIAS conga_render)
set_target_properties(conga_render PROPERTIES EXPORT_NAME render POSITION_INDEPENDENT_CODE ON)
target_link_libraries(conga_render PUBLIC conga::conga)
target_include_directories(conga_render PRIVATE ${CONGA_GLCOREARB_DIR} ${CONGA_OSMESA_INCLUDE_DIRS})
# Plain library paths (not imported targets), so the installed export needs no find_dependency.
target_link_libraries(conga_render PRIVATE ${CONGA_OSMESA_LINK_LIBRARIES} ${PNG_LIBRARIES})
target_compile_definitions(conga_render PRIVATE ${PNG_DEFINITIONS})
target_include_directories(conga_render PRIVATE ${PNG_INCLUDE_DIRS})
if(CONGA_EGL_FOUND)
  target_include_directories(conga_render PRIVATE ${CONGA_EGL_INCLUDE_DIRS})
  target_link_libraries(conga_render PRIVATE ${CONGA_EGL_LINK_LIBRARIES})
  target_compile_definitions(conga_render PRIVATE CONGA_RENDER_HAVE_EGL=1)
  message(STATUS "conga: render component with OSMesa and EGL back-ends")
else()
  target_compile_definitions(conga_render PRIVATE CONGA_RENDER_HAVE_EGL=0)
  message(STATUS "conga: render component with the OSMesa back-end only (EGL not found)")
endif()
conga_target_warnings(conga_render)

set(CONGA_EXPORTED_TARGETS ${CONGA_EXPORTED_TARGETS} conga_render PARENT_SCOPE)
