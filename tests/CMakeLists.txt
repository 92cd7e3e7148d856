# Each test area is a folder with its own CMakeLists.txt.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB ROTAVG_TEST_AREAS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${ROTAVG_TEST_AREAS})
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
