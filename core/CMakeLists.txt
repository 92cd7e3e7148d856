# rotavg::core — Eigen and small packaged libraries only. No VTK, no Qt.
file(GLOB_RECURSE ROTAVG_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(rotavg_core STATIC ${ROTAVG_CORE_SOURCES})
add_library(rotavg::core ALIAS rotavg_core)
target_include_directories(rotavg_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                       PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rotavg_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                                  PRIVATE OpenMP::OpenMP_CXX FastFloat::fast_float)
target_compile_definitions(rotavg_core PUBLIC ROTAVG_VERSION="${PROJECT_VERSION}")
set_target_properties(rotavg_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
