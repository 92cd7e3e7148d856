# The rotavg Python module: the package rotavg/ (its public face in
# __init__.py, the stubs made from the option tables) around _rotavg, a
# pybind11 module over rotavg::core only. In the build tree it is
# ${CMAKE_BINARY_DIR}/python/rotavg (PYTHONPATH=build/python); installed into
# ROTAVG_PYTHON_DIR of the prefix, component Python (the python3-rotavg .deb).
set(ROTAVG_PYTHON_DIR lib/python3/dist-packages CACHE STRING
    "Where the rotavg package is installed, relative to the prefix (Debian's site path)")
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/rotavg)

pybind11_add_module(_rotavg MODULE NO_EXTRAS src/module.cpp src/analysis_call.cpp
                    src/array_input.cpp src/groups.cpp src/interruptible.cpp
                    src/json_to_python.cpp src/markers.cpp src/request_options.cpp)
target_link_libraries(_rotavg PRIVATE rotavg::core)
set_target_properties(_rotavg PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The pure-Python part beside it, and the stubs, written by the built module
# from the option tables (make_stub.py), so a new option is typed at once.
add_custom_command(OUTPUT ${package_dir}/__init__.py
                   COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/rotavg/__init__.py
                           ${package_dir}/__init__.py
                   DEPENDS rotavg/__init__.py)
add_custom_command(OUTPUT ${package_dir}/__init__.pyi ${package_dir}/py.typed
                   COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}
                           ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/make_stub.py
                           ${package_dir}/__init__.pyi
                   COMMAND ${CMAKE_COMMAND} -E touch ${package_dir}/py.typed
                   DEPENDS _rotavg ${package_dir}/__init__.py make_stub.py)
add_custom_target(rotavg_python ALL DEPENDS ${package_dir}/__init__.pyi)

install(TARGETS _rotavg LIBRARY DESTINATION ${ROTAVG_PYTHON_DIR}/rotavg COMPONENT Python)
install(FILES ${package_dir}/__init__.py ${package_dir}/__init__.pyi ${package_dir}/py.typed
        DESTINATION ${ROTAVG_PYTHON_DIR}/rotavg COMPONENT Python)
