# rotavg::widgets — the Qt6 widgets of rotavg-gui: the VTK view (our own
# QOpenGLWidget host; Debian's VTK Qt module is Qt5 and is not linked), the
# panels and the main window. Depends on rotavg::core and rotavg::render.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGLWidgets Concurrent)
find_package(VTK REQUIRED COMPONENTS RenderingOpenGL2 RenderingUI InteractionStyle)

file(GLOB ROTAVG_WIDGETS_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/include/rotavg/widgets/*.hpp)
add_library(rotavg_widgets STATIC ${ROTAVG_WIDGETS_SOURCES}
            ${PROJECT_SOURCE_DIR}/resources/rotavg.qrc)
add_library(rotavg::widgets ALIAS rotavg_widgets)
set_target_properties(rotavg_widgets PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(rotavg_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rotavg_widgets
    PUBLIC rotavg::core rotavg::render Qt6::Widgets Qt6::OpenGLWidgets
           VTK::RenderingOpenGL2 VTK::RenderingUI VTK::InteractionStyle
    PRIVATE Qt6::Concurrent)
# Sample data sets are read from the source tree (or ROTAVG_DATA_DIR at run time).
target_compile_definitions(rotavg_widgets PRIVATE
    ROTAVG_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/resources/datasets")
vtk_module_autoinit(TARGETS rotavg_widgets
    MODULES VTK::RenderingOpenGL2 VTK::RenderingUI VTK::InteractionStyle)
