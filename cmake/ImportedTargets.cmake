# Imported targets for dependencies without usable CMake configs. Also installed with the package,
# so that find_package(icub_twin) consumers get the same targets.
find_package(PkgConfig REQUIRED)
if(TARGET vlfeat::vlfeat)
  return()
endif()

# VLFeat and liblinear ship neither CMake configs nor pkg-config files on Debian.
find_path(VLFEAT_INCLUDE_DIR vl/generic.h REQUIRED)
find_library(VLFEAT_LIBRARY vl REQUIRED)
add_library(vlfeat::vlfeat UNKNOWN IMPORTED)
set_target_properties(vlfeat::vlfeat PROPERTIES IMPORTED_LOCATION ${VLFEAT_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${VLFEAT_INCLUDE_DIR})

find_path(LIBLINEAR_INCLUDE_DIR linear.h PATH_SUFFIXES liblinear REQUIRED)
find_library(LIBLINEAR_LIBRARY linear REQUIRED)
add_library(liblinear::liblinear UNKNOWN IMPORTED)
set_target_properties(liblinear::liblinear PROPERTIES IMPORTED_LOCATION ${LIBLINEAR_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${LIBLINEAR_INCLUDE_DIR})

# OpenBLAS (pthread flavour, Debian libopenblas-pthread-dev) for the coders' descriptor × atom
# products (cblas_sgemm): run-time CPU dispatch (AVX2/AVX-512) that a baseline-x86-64 Eigen lacks.
# librecognition sets it to one thread per caller, so parallelism over images stays ours.
find_path(OPENBLAS_INCLUDE_DIR cblas.h HINTS /usr/include/${CMAKE_LIBRARY_ARCHITECTURE}/openblas-pthread REQUIRED)
find_library(OPENBLAS_LIBRARY openblas HINTS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/openblas-pthread REQUIRED)
add_library(openblas::openblas UNKNOWN IMPORTED)
set_target_properties(openblas::openblas PROPERTIES IMPORTED_LOCATION ${OPENBLAS_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${OPENBLAS_INCLUDE_DIR})

# urdfdom's config exposes variables, not targets.
add_library(urdfdom::urdfdom INTERFACE IMPORTED)
set_target_properties(urdfdom::urdfdom PROPERTIES INTERFACE_LINK_LIBRARIES "${urdfdom_LIBRARIES}"
                      INTERFACE_INCLUDE_DIRECTORIES "${urdfdom_INCLUDE_DIRS}")

if(ICUB_TWIN_GL_BACKEND STREQUAL "OSMESA")
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
  add_library(icub_twin::gl INTERFACE IMPORTED)
  set_target_properties(icub_twin::gl PROPERTIES INTERFACE_LINK_LIBRARIES PkgConfig::OSMESA)
elseif(ICUB_TWIN_GL_BACKEND STREQUAL "EGL")
  # libEGL for the context, glvnd's libOpenGL for the GL entry points (no GLX, no X).
  pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl opengl)
  add_library(icub_twin::gl INTERFACE IMPORTED)
  set_target_properties(icub_twin::gl PROPERTIES INTERFACE_LINK_LIBRARIES PkgConfig::EGL)
else()
  message(FATAL_ERROR "ICUB_TWIN_GL_BACKEND must be OSMESA or EGL, not '${ICUB_TWIN_GL_BACKEND}'")
endif()

