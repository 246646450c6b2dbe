add_executable(spinpdr main.cpp cmd_fit_steps.cpp cmd_import.cpp cmd_info.cpp cmd_keys.cpp cmd_map.cpp cmd_merge.cpp cmd_report.cpp cmd_run.cpp cmd_sim.cpp output_folder.cpp usage.cpp)
target_link_libraries(spinpdr PRIVATE spinpdr::io spinpdr::config spinpdr::pdr spinpdr::pipeline spinpdr::batch spinpdr::report spinpdr::sim spinpdr::study spinpdr::mapmatch spinpdr::reference
                                      mrpt::system CLI11::CLI11)
target_compile_definitions(spinpdr PRIVATE SPINPDR_VERSION="${PROJECT_VERSION}")
spinpdr_warnings(spinpdr)
install(TARGETS spinpdr RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
