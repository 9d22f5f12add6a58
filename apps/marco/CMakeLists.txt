# SPDX-License-Identifier: BSD-3-Clause
# marco: the headless command line tool. One file per subcommand, a thin main().
add_executable(marco
  main.cpp Cli.cpp MapOptions.cpp
  cmd_map_info.cpp cmd_map_check.cpp cmd_map_render.cpp cmd_map_convert.cpp
  cmd_config.cpp cmd_bench_map.cpp cmd_plan.cpp cmd_bench_plan.cpp cmd_record.cpp cmd_replay.cpp cmd_bench_sim.cpp
  cmd_bench_follow.cpp cmd_bench_session.cpp cmd_camera.cpp cmd_bench_camera.cpp cmd_ptu.cpp cmd_bench_head.cpp cmd_bench_render.cpp cmd_bench_localize.cpp cmd_localize.cpp cmd_map_build.cpp cmd_bench_mapping.cpp cmd_bench_ros.cpp cmd_run.cpp TerminalProgress.cpp
  bench/OmplPrm.cpp bench/MrptSimple2D.cpp)
target_include_directories(marco SYSTEM PRIVATE ${TCLAP_INCLUDE_DIR} ${OMPL_INCLUDE_DIRS})
target_link_libraries(marco PRIVATE marco_cli_common marco::pacing marco::localize marco::mapping marco::map marco::planner marco::render marco::connect marco::control marco::follow marco::evaluation marco::sim marco::session marco::mission marco::camera nlohmann_json::nlohmann_json
                      mrpt::config mrpt::nav ${OMPL_LIBRARIES} marco_warnings)
marco_use_pch(marco tool)
target_compile_definitions(marco PRIVATE MARCO_VERSION="${PROJECT_VERSION}"
  MARCO_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps"
  MARCO_MISSIONS_DIR="${PROJECT_SOURCE_DIR}/share/missions" MARCO_MRPT_DATASETS_DIR="/usr/share/mrpt/datasets")
install(TARGETS marco RUNTIME DESTINATION bin)
# marco bench ros: a roscpp subscriber to a fleet, where ROS 1 is installed
if(MARCO_ROS_FOUND)
  target_link_libraries(marco PRIVATE PkgConfig::MARCO_ROS)
  target_compile_definitions(marco PRIVATE MARCO_WITH_ROS=1)
endif()
