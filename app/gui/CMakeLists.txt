# `rotavg-gui`: the Qt6 desktop application.
add_executable(rotavg-gui main.cpp)
target_link_libraries(rotavg-gui PRIVATE rotavg::widgets)
install(TARGETS rotavg-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT Runtime)
