# rotavg::core — Eigen and small packaged libraries only. No VTK, no Qt.
add_library(rotavg_core STATIC
    src/confidence/asymptotic.cpp src/confidence/bootstrap.cpp src/confidence/confidence.cpp
    src/confidence/dispersion.cpp src/confidence/quantiles.cpp src/confidence/region_geometry.cpp
    src/axis_trust.cpp src/euler.cpp src/outliers.cpp src/group_results.cpp src/results_csv.cpp src/samples_csv.cpp src/results_expect.cpp src/results_json.cpp
    src/results_record.cpp src/rotation.cpp src/text.cpp
    src/selection/describe_selection.cpp src/selection/parse_selection.cpp
    src/selection/select_samples.cpp
    src/request/analyse.cpp src/request/analyse_groups.cpp src/request/analysis_json.cpp
    src/request/analysis_option_tables.cpp
    src/request/option_table.cpp src/request/read_option_table.cpp
    src/request/request_arguments.cpp
    src/request/selection_option_table.cpp
    src/generators/case1.cpp src/generators/case2.cpp src/generators/check_generated.cpp src/generators/case3.cpp
    src/generators/normal_sampler.cpp src/generators/pendulum.cpp
    src/generators/pendulum_markers.cpp src/generators/rigid_fit.cpp
    src/io/input_error.cpp src/io/read_input.cpp src/io/read_rotations.cpp src/io/sniff.cpp
    src/io/text/column_choice.cpp src/io/text/first_line.cpp src/io/text/read_convert.cpp src/io/text/read_diagnostics.cpp
    src/io/rotation_format.cpp src/io/text/read_layout.cpp src/io/text/read_rows.cpp
    src/io/text/read_stream.cpp src/io/text/read_table.cpp src/io/text/read_text.cpp src/io/text/row_keys.cpp
    src/io/arrays/array_blocks.cpp src/io/arrays/array_choice.cpp src/io/arrays/array_file.cpp
    src/io/arrays/array_rotations.cpp src/io/arrays/array_shape.cpp src/io/arrays/matio_library.cpp
    src/io/arrays/npy_header.cpp src/io/arrays/read_mat.cpp src/io/arrays/read_memory.cpp src/io/arrays/read_npy.cpp
    src/io/arrays/zip_directory.cpp
    src/io/markers/c3d_parameters.cpp src/io/markers/marker_columns.cpp
    src/io/markers/marker_text.cpp src/io/markers/markers_c3d.cpp src/io/markers/markers_csv.cpp
    src/io/markers/markers_trc.cpp src/io/markers/read_marker_set.cpp
    src/io/markers/read_markers.cpp src/io/markers/write_c3d.cpp src/io/markers/write_trc.cpp
    src/io/output/output_file.cpp src/io/output/protected_inputs.cpp
    src/io/output/temporary_copy.cpp src/io/output/write_rotations.cpp
    src/markers/fit_frame.cpp src/markers/fit_markers.cpp src/markers/select_markers.cpp
    src/markers/find_clusters.cpp src/markers/relative_fit.cpp src/markers/rigidity.cpp
    src/markers/survey_markers.cpp
    src/methods/arithmetic_means.cpp src/methods/average.cpp src/methods/catalog.cpp
    src/methods/damped_newton.cpp src/methods/euclidean.cpp src/methods/geodesic_median.cpp src/methods/hinge_axis.cpp
    src/methods/kernel_choice.cpp src/methods/l1_stats.cpp src/methods/log_stats.cpp
    src/methods/median_exact.cpp src/methods/moments.cpp src/methods/riemannian_common.cpp
    src/methods/global_minimum.cpp src/methods/riemannian_log.cpp src/methods/riemannian_rotvec.cpp
    src/methods/robust_mean.cpp src/methods/robust_scale.cpp src/methods/rotvec_stats.cpp src/methods/rotvec_sum.cpp
    src/methods/result_axis.cpp src/methods/shared_work.cpp src/methods/spread.cpp)
add_library(rotavg::core ALIAS rotavg_core)
target_include_directories(rotavg_core
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# fast_float is header-only and used in src/ alone: an installed static library
# needs nothing of it, so its users need not find it. libmatio (MAT-files) is
# loaded with dlopen on first use (matio_library.hpp): only its header at build
# time. zlib (.npz) is linked by the archive's users: rotavgConfig.cmake finds it;
# by name (-lz), so that the static link of `rotavg` takes libz.a.
target_link_libraries(rotavg_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                                  PRIVATE OpenMP::OpenMP_CXX $<BUILD_INTERFACE:FastFloat::fast_float>
                                          z ${CMAKE_DL_LIBS})
target_include_directories(rotavg_core PRIVATE ${MATIO_INCLUDE_DIRS})
set_property(SOURCE src/io/arrays/matio_library.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             ROTAVG_MATIO_SONAME="${ROTAVG_MATIO_SONAME}")
target_compile_definitions(rotavg_core PUBLIC ROTAVG_VERSION="${PROJECT_VERSION}")
set_target_properties(rotavg_core PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core)
# No fused multiply-add unless the source asks for one: the AVX2 and baseline
# builds of the kernels (methods/kernel_choice.hpp) then give the same bits,
# and so do compilers that contract differently.
target_compile_options(rotavg_core PRIVATE -ffp-contract=off)
# The Newton kernels of ri-rv, ri-m and ri-l1 select between the arms of their
# formulas; with trapping maths (and errno from sqrt) GCC keeps them as
# branches and the loops scalar. These flags change no result: IEEE operations
# round the same, only the exception flags nobody reads differ.
set_property(SOURCE src/methods/rotvec_stats.cpp src/methods/log_stats.cpp
             src/methods/l1_stats.cpp APPEND
             PROPERTY COMPILE_OPTIONS -fno-trapping-math -fno-math-errno)

# Installed as rotavg::core (packaging/ writes the package files around the
# export): the library and its headers, the Development component.
install(TARGETS rotavg_core EXPORT rotavgTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT Development
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/rotavg DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT Development)
