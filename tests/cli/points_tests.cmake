# `hillshadow points`: the same answers as the series and mask rasters at pixel centres, and
# bad points files named with the line of the bad row (input errors: exit 1).
set(PTS ${CMAKE_SOURCE_DIR}/tests/data/points)
set(PTS_DAY --date 2026-06-21 --step 1h)
add_test(NAME cli.points_match_series COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/points_match_series.sh ${HS} ${SAMPLE} ${OUT} ${HILLSHADOW_SHARED_DEM_DIR})
add_test(NAME cli.points_good_csv COMMAND ${HS} points ${SAMPLE} ${PTS}/good.csv ${PTS_DAY} --format jsonl -q)
set_tests_properties(cli.points_good_csv PROPERTIES PASS_REGULAR_EXPRESSION
  "^\\{\"id\": \"ridge, north\", \"x\": -84\\.2, \"y\": 36\\.6, \"lon\": -84\\.2, \"lat\": 36\\.6, \"height\": 1\\.5, \"status\": \"ok\", \"date\": \"2026-06-21\", \"sunhours\": [0-9.]+, \"firstlight\": [0-9.]+, \"lastlight\": [0-9.]+, \"beam\": [0-9.e+]+\\}\n\\{\"id\": \"valley\", .*\"height\": 0, \"status\": \"ok\"")
add_test(NAME cli.points_csv_header COMMAND ${HS} points ${SAMPLE} ${PTS}/good.csv --time 2026-06-21T12:00Z -q)
set_tests_properties(cli.points_csv_header PROPERTIES PASS_REGULAR_EXPRESSION
  "^id,x,y,lon,lat,height,status,shadow\n\"ridge, north\",-84\\.2,36\\.6,-84\\.2,36\\.6,1\\.5,ok,[01]\nvalley,")
hillshadow_cli_test(points_missing_lat 1 "missing_lat.csv:3: missing lat" points ${SAMPLE} ${PTS}/missing_lat.csv ${PTS_DAY})
hillshadow_cli_test(points_not_a_number 1 "not_a_number.csv:5: x 'abc' is not a number" points ${SAMPLE} ${PTS}/not_a_number.csv ${PTS_DAY})
hillshadow_cli_test(points_negative_height 1 "negative_height.csv:3: height_above_ground must be a number >= 0" points ${SAMPLE} ${PTS}/negative_height.csv ${PTS_DAY})
hillshadow_cli_test(points_both_pairs 1 "both_pairs.csv:1: give either x,y or lon,lat columns, not both" points ${SAMPLE} ${PTS}/both_pairs.csv ${PTS_DAY})
hillshadow_cli_test(points_bad_geometry 1 "bad_geometry.geojson:6: geometry is not a Point \\(LineString\\)" points ${SAMPLE} ${PTS}/bad_geometry.geojson ${PTS_DAY})
hillshadow_cli_test(points_bad_geojson_height 1 "bad_height.geojson:4: height_above_ground must be a number >= 0" points ${SAMPLE} ${PTS}/bad_height.geojson ${PTS_DAY})
hillshadow_cli_test(points_bad_json 1 "bad_json.geojson:4: expected ','" points ${SAMPLE} ${PTS}/bad_json.geojson ${PTS_DAY})
hillshadow_cli_test(points_no_when 2 "--time, --date or --date-range" points ${SAMPLE} ${PTS}/good.csv)
hillshadow_cli_test(points_no_step 2 "--step is required" points ${SAMPLE} ${PTS}/good.csv --date 2026-06-21)
hillshadow_cli_test(points_time_and_date 2 "excludes" points ${SAMPLE} ${PTS}/good.csv --time 2026-06-21T12:00Z --date 2026-06-21)
hillshadow_cli_test(points_range_timeline_csv 2 "--timeline with --date-range: use --format jsonl" points ${SAMPLE} ${PTS}/good.csv --date-range 2026-06-21..2026-06-22 --step 1h --timeline)
