# `cpack -G DEB` in the build folder: rotavg_VERSION_ARCH.deb (the programs,
# data, menu entry, man pages, completion) and rotavg-dev_VERSION_ARCH.deb
# (rotavg::core for find_package), and python3-rotavg_VERSION_ARCH.deb (the
# Python module, when built). Install with `apt install ./rotavg_*.deb`.
set(CPACK_PACKAGE_NAME rotavg)
set(CPACK_PACKAGE_VENDOR "rotavg")
set(CPACK_PACKAGE_CONTACT "rotavg maintainers <maintainers@rotavg.invalid>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "average of a set of 3D rotations, by every method")
set(CPACK_PACKAGE_DESCRIPTION
    "rotavg computes the average of a set of 3D rotations by every method of Sharf, Wolf and "
    "Rubin (2010) and shows the data and the averages in an interactive 3D view.")
string(JOIN "" CPACK_PACKAGE_DESCRIPTION ${CPACK_PACKAGE_DESCRIPTION})
set(CPACK_GENERATOR DEB)
set(CPACK_STRIP_FILES ON)
set(CPACK_COMPONENTS_ALL Runtime Development)
if(TARGET _rotavg)
  list(APPEND CPACK_COMPONENTS_ALL Python)
endif()
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME rotavg)
# The shared libraries the programs link, as Debian packages (dpkg-shlibdeps),
# and what they load at run time, which no link line shows: Qt's X11 platform
# plugin, Mesa's GL drivers, and a font for the window's text.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# libmatio is dlopened for MAT-files (core/src/io/arrays/matio_library.hpp).
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "libmatio11")
if(TARGET rotavg-gui)
  string(APPEND CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS
         ", qt6-qpa-plugins, libgl1-mesa-dri, fonts-dejavu-core")
endif()

set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME rotavg-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
# rotavg::core's headers use Eigen and nlohmann-json; its archive needs OpenMP,
# which the compiler brings (libgomp), and zlib; it loads libmatio at run time
# for MAT-files.
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
    "libeigen3-dev (>= 3.4), nlohmann-json3-dev (>= 3), zlib1g-dev, libmatio11")
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION}")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION
    "The averaging library rotavg::core (static; Eigen, zlib) for find_package(rotavg).")

# The Python module (python/), built for this interpreter's minor version: its
# shared libraries (dpkg-shlibdeps), Debian's python3 of that version and NumPy,
# which it imports; SciPy only for as_scipy().
if(TARGET _rotavg)
  math(EXPR next_minor "${Python3_VERSION_MINOR} + 1")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-rotavg)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SHLIBDEPS ON)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
      "python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}~), python3 (<< ${Python3_VERSION_MAJOR}.${next_minor}), python3-numpy, libmatio11")
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SUGGESTS "python3-scipy")
  set(CPACK_COMPONENT_PYTHON_DESCRIPTION
      "The rotavg Python module: rotavg.average and rotavg.read on NumPy arrays, over rotavg::core.")
endif()

include(CPack)
