# render/: the OSMesa renderer and the FFmpeg video writer. OSMesa, FFmpeg and libpng
# are PRIVATE: no other folder sees their headers. Link libOSMesa only (it carries the
# GL entry points); adding libGL makes every GL call go nowhere.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
find_package(PNG REQUIRED)
if(NOT TARGET assimp::assimp)
  find_package(assimp REQUIRED)
endif()

file(GLOB HEAVESIM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(heavesim_render STATIC ${HEAVESIM_RENDER_SOURCES})
target_include_directories(heavesim_render PUBLIC ${CMAKE_SOURCE_DIR})
# the assets are found at run time (common/shared_module.h, HeaveSimDataDir): no path of
# the build is compiled in
target_compile_definitions(heavesim_render PRIVATE GL_GLEXT_PROTOTYPES)
target_link_libraries(heavesim_render PUBLIC Eigen3::Eigen PRIVATE heavesim_common PkgConfig::OSMESA PkgConfig::FFMPEG assimp::assimp PNG::PNG)
heavesim_pch(heavesim_render OWNER heavesim_sea)
