# End-to-end tests of `riskplan map` (cli/map_command.cc), through the CLI test
# driver of tests/cli/ (riskplan_cli_test: exit status, message, and what is left on disk).
if(NOT TARGET riskplan OR NOT COMMAND riskplan_cli_test)
  return()
endif()

set(_md ${CMAKE_CURRENT_LIST_DIR}/../data/maps)
set(_mw ${CMAKE_CURRENT_BINARY_DIR}/cli_maps)
file(MAKE_DIRECTORY ${_mw})

riskplan_cli_test(map_voxelise_default_world_writes_a_known_bt
  EXPECT success REGEX "wrote .*default.bt: 10240000 known voxels of 0.25 m"
  OUT ${_mw}/default.bt OUT_STATE created
  ARGS map voxelise --world default --resolution 0.25 --out ${_mw}/default.bt)
riskplan_cli_test(map_voxelise_unknown_shape_names_file_line_and_field
  EXPECT 2 REGEX "bad_shape.yaml:5: obstacles\\[1\\].shape: unknown shape 'sphere' \\(valid: box, cylinder\\)"
  OUT ${_mw}/bad_shape.bt OUT_STATE absent
  ARGS map voxelise --world ${_md}/bad_shape.yaml --out ${_mw}/bad_shape.bt)
riskplan_cli_test(map_voxelise_failure_keeps_an_existing_file
  EXPECT 2 REGEX "--resolution: resolution_in_meters = -1 must be finite and > 0"
  OUT ${_mw}/kept.bt OUT_STATE unchanged
  ARGS map voxelise --world two-houses --resolution -1 --out ${_mw}/kept.bt)
riskplan_cli_test(map_voxelise_unknown_world_lists_the_built_in_ones
  EXPECT 2 REGEX "unknown built-in world 'moon' \\(valid: default, two-houses\\)"
  ARGS map voxelise --world moon --out ${_mw}/moon.bt)
riskplan_cli_test(map_stats_prints_the_empirical_height_prior
  EXPECT success REGEX " 6\\.00,   7\\.00.  +1800 +80 +0\\.0444"
  OUT ${_mw}/two_houses_stats.csv OUT_STATE created
  ARGS map stats --map two-houses --resolution 1 --out ${_mw}/two_houses_stats.csv)
riskplan_cli_test(map_stats_truncated_bt_names_the_file
  EXPECT 2 REGEX "truncated.bt: truncated: the tree data ends at byte"
  OUT ${_mw}/truncated_stats.csv OUT_STATE absent
  ARGS map stats --map ${_md}/truncated.bt --out ${_mw}/truncated_stats.csv)
riskplan_cli_test(map_render_two_houses_writes_a_png
  EXPECT success REGEX "wrote .*two_houses.png"
  OUT ${_mw}/two_houses.png OUT_STATE created
  ARGS map render --map two-houses --resolution 0.5 --out ${_mw}/two_houses.png)
riskplan_cli_test(map_render_truncated_map_keeps_an_existing_png
  EXPECT 2 REGEX "truncated.bt: truncated"
  OUT ${_mw}/kept.png OUT_STATE unchanged
  ARGS map render --map ${_md}/truncated.bt --out ${_mw}/kept.png)
