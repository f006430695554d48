find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(bccspline_tests
  test_context.cpp
  test_derivatives.cpp
  test_exact.cpp
  test_exact_data.cpp
  test_exact_pointfold.cpp
  test_filters.cpp
  test_filter_registry.cpp
  test_frequency_response.cpp
  test_precise.cpp
  test_prefilter.cpp
  test_reconstruct.cpp
  test_render.cpp
  test_render_exact.cpp
  test_render_gradient_volume.cpp
  test_render_raycast.cpp
  test_render_blocks.cpp
  test_resample.cpp
  test_signals.cpp
  test_method_choice.cpp
  test_table_cache.cpp
  test_tables.cpp
  test_truncated_octahedron.cpp
  test_volume_io.cpp
)
# The tests reach internals (the OpenCL layer, build options, the table cache) through the static
# bccspline_internal, not through exported symbols of the shared library.
target_link_libraries(bccspline_tests PRIVATE bccspline_internal Catch2::Catch2WithMain)
target_compile_options(bccspline_tests PRIVATE -Wall -Wextra)
# Golden images and transfer functions of the render tests (tests/data/README.md).
target_compile_definitions(bccspline_tests PRIVATE BCCSPLINE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
# The volume file tests write their NIfTI and gzip input with niftilib's header struct and zlib.
include(${PROJECT_SOURCE_DIR}/cmake/volume_io_deps.cmake)
target_include_directories(bccspline_tests SYSTEM PRIVATE ${BCCSPLINE_VOLUME_IO_INCLUDE_DIRS})
target_link_libraries(bccspline_tests PRIVATE ${BCCSPLINE_VOLUME_IO_LIBRARIES})
# The on-disk table cache is off for every test: a test must exercise the tabulation of this
# build, not read a table a user's earlier run (or an older build) left in ~/.cache. The cache
# tests point BCCSPLINE_CACHE_DIR at a temporary folder of their own.
set(BCCSPLINE_TEST_ENVIRONMENT "BCCSPLINE_CACHE_DIR=off")
catch_discover_tests(bccspline_tests PROPERTIES TIMEOUT 600 ENVIRONMENT "${BCCSPLINE_TEST_ENVIRONMENT}")

# The command-line program: output format and clear failures.
set(cli $<TARGET_FILE:bccspline_cli>)
set(fails ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_failure.sh)
# A command that must succeed with output matching --matches (and none matching --not-matching);
# on failure it prints what was expected and everything that came (tests/cli/expect_output.py).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(expect ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_output.py)
add_test(NAME cli.kernel.values COMMAND ${expect} --matches "^0 0 0 1\n0.5 0.5 0.5 0\n0.25 0 0 0.[0-9]+\n$" -- ${cli} kernel --filter bcc1 0,0,0 0.5,0.5,0.5 0.25,0,0)
add_test(NAME cli.error.json COMMAND ${expect} --matches "^{\"signal\":\"ml\",\"lattice\":\"bcc\",\"filter\":\"bcc1\",\"resolution\":16,\"samples\":8192,\"rms\":0\\.[0-9]+,\"max\":0\\.[0-9]+,\"grad_mean_deg\":[0-9.]+,\"grad_p95_deg\":[0-9.]+(,\"method\":\"exact\")?}\n$" -- ${cli} error --signal ml --filter bcc1 --resolution 16 --json --points 2000)
# bcc1 interpolates, and the origin is a lattice point of every grid: f̃(0) = f(0) = 0.6.
add_test(NAME cli.reconstruct COMMAND ${expect} --matches "^0 0 0 0\\.(6|6000000[0-9]+|59999[0-9]+)\n0.1[0-9]* 0.2[0-9]* 0.3[0-9]* 0\\.[0-9]+\n$" -- ${cli} reconstruct --signal ml --resolution 16 --filter bcc1 0,0,0 0.1,0.2,0.3)
# The exact method (tests/test_exact.cpp): bcc1 is 1 at the origin, 0 on the support's vertices and
# 49/128 = 0.3828125 at (¼, ¼, ¼); the table method of old, under its new name; the exact gradient.
add_test(NAME cli.kernel.exact COMMAND ${expect} --matches "^0 0 0 1\n0.5 0.5 0.5 0\n0.25 0.25 0.25 0\\.3828[0-9]+\n$" -- ${cli} kernel --filter bcc1 --method exact 0,0,0 0.5,0.5,0.5 0.25,0.25,0.25)
add_test(NAME cli.kernel.table_method COMMAND ${expect} --matches "^0 0 0 0\\.9[0-9]+\n$" -- ${cli} kernel --filter bcc1 --table-method fft --table-size 64 0,0,0)
add_test(NAME cli.reconstruct.exact COMMAND ${expect} --matches "^0 0 0 0\\.(6|6000000[0-9]+|59999[0-9]+)\n$" -- ${cli} reconstruct --signal ml --resolution 16 --filter bcc1 --method exact 0,0,0)
add_test(NAME cli.error.exact COMMAND ${expect} --matches "\"gradient\":\"analytic\",\"method\":\"exact\"}\n$" -- ${cli} error --signal gauss --filter bcc2 --resolution 16 --method exact
         --gradient analytic --points 2000 --json)
# bccspline calibrate (docs/exact.md, "Choosing the method"): both figures for cc2 on this device,
# and with the cache off (as ctest runs) the notice that they held for this run only.
add_test(NAME cli.calibrate COMMAND ${expect} --matches "\\| cc2 \\| [0-9.]+ \\| [0-9.]+ \\| (exact|table) \\| [0-9.]+ \\| (exact|table) \\|.*held for this run only" -- ${cli} calibrate --filter cc2 --quiet)
add_test(NAME cli.fails.method_choice_unknown COMMAND ${fails} "BCCSPLINE_METHOD_CHOICE='fast' is not one of"
         env BCCSPLINE_METHOD_CHOICE=fast ${cli} kernel --filter cc2 0,0,0)
# Checked before any work: filters would print its report's first tables, calibrate measure.
foreach(command filters calibrate)
  add_test(NAME cli.fails.method_choice_before_${command} COMMAND ${fails} "BCCSPLINE_METHOD_CHOICE='fast' is not one of"
           env BCCSPLINE_METHOD_CHOICE=fast ${cli} ${command} --quiet)
  set_tests_properties(cli.fails.method_choice_before_${command} PROPERTIES TIMEOUT 10)
endforeach()
# What calibrate says it recorded, and a cache folder that holds what it cannot read.
foreach(case cache_is_file name_is_folder indicator table_folder read_only)
  add_test(NAME cli.cache.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cache_files.sh ${case} ${cli})
  set_tests_properties(cli.cache.${case} PROPERTIES SKIP_RETURN_CODE 77)
endforeach()
# Analytic gradients and the precise mode (tests/test_derivatives.cpp, tests/test_precise.cpp).
add_test(NAME cli.error.analytic COMMAND ${expect} --matches "\"gradient\":\"analytic\"}\n$" -- ${cli} error --signal gauss --filter bcc3 --resolution 16 --gradient analytic
         --table-size 64 --points 2000 --json)
add_test(NAME cli.reconstruct.precise COMMAND ${expect} --matches "^0 0 0 0\\.(6|6000000000000[0-9]*|5999999999999[0-9]*)\n$" -- ${cli} reconstruct --signal ml --resolution 16 --filter bcc1 --precise 0,0,0)
# The paper's comparison by tables, as the figures' table.md (no method column), unless --method.
add_test(NAME cli.error.paper_table COMMAND ${expect} --matches "\"filter\": \"cc3\",[ \n]*\"resolution\": 121" --not-matching "\"method\"" -- ${cli} error --table --json --points 1000 --table-size 32 --quiet)
add_test(NAME cli.error.prefilter COMMAND ${expect} --matches "\"grad_p95_deg\":[0-9.e-]+,\"prefilter\":\"quasi\"}\n$" -- ${cli} error --signal gauss --filter bcc3 --resolution 8 --json --points 2000 --prefilter quasi --table-size 32)
add_test(NAME cli.devices COMMAND ${expect} --matches "Portable Computing Language" -- ${cli} devices)
add_test(NAME cli.version COMMAND ${expect} --matches "^bccspline ${PROJECT_VERSION}\n$" -- ${cli} version)
# The filter report, run once and checked table by table (tests/cli/filters.sh); --table 32 is
# --table-size 32.
add_test(NAME cli.filters COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/filters.sh ${cli})

foreach(case
    "unknown_filter|unknown filter 'bcc-x'|kernel --filter bcc-x 0,0,0"
    "order_out_of_range|order out of range|kernel --filter bcc9 0,0,0"
    "bad_point|bad point '0,0'|kernel --filter bcc1 0,0"
    "bad_number|bad point '1,a,2'|kernel --filter bcc1 1,a,2"
    "no_points|at least one point|kernel --filter bcc1"
    "bad_resolution|resolution 7 is out of range|kernel --filter bcc1 --table-size 7 0,0,0"
    "not_a_number|--table-size expects a whole number|kernel --filter bcc1 --table-size many 0,0,0"
    "no_exact_form|no exact spatial form|kernel --filter bcc3 --table-method exact 0,0,0"
    "unknown_table_method|unknown table method 'dft'|kernel --filter bcc1 --table-method dft 0,0,0"
    "unknown_method|unknown kernel method 'fast' \\(expected automatic, exact or table\\)|kernel --filter bcc1 --method fast 0,0,0"
    "method_fft|how a table is made is --table-method|kernel --filter bcc1 --method fft 0,0,0"
    "no_exact_method|bcc4 has no exact method \\(only bcc0, bcc1, bcc2, bcc3, box-linear, box-cubic, cc0, cc1, cc2 and cc3 do\\)|kernel --filter bcc4 --method exact 0,0,0"
    "error_no_exact_method|bcc4 has no exact method|error --filter bcc4 --resolution 16 --method exact"
    "reconstruct_no_exact_method|bcc5 has no exact method|reconstruct --filter bcc5 --resolution 8 --method exact 0,0,0"
    "exact_neighbours|--neighbours applies to the table method|error --filter bcc1 --resolution 16 --method exact --neighbours filter"
    "exact_precise|--method exact applies to the device path|reconstruct --filter bcc1 --resolution 16 --precise --method exact 0,0,0"
    "exact_gradient_indicator|piecewise constant|error --filter cc0 --resolution 16 --method exact --gradient analytic --points 100"
    "unknown_device|no OpenCL device matches 'nosuch'|kernel --device nosuch --filter bcc1 0,0,0"
    "calibrate_no_exact|bcc4: it has no exact method|calibrate --filter bcc4"
    "calibrate_unknown_filter|unknown filter 'bcc-x'|calibrate --filter cc2,bcc-x"
    "calibrate_positional|calibrate takes no positional arguments|calibrate cc2"
    "unknown_option|unknown option --colour|filters --colour"
    "unknown_signal|unknown signal 'ml2'|error --signal ml2 --filter bcc1 --resolution 16"
    "lattice_mismatch|filter bcc1 reconstructs bcc data|error --filter bcc1 --lattice cc --resolution 16"
    "no_resolution|error needs --resolution N|error --filter bcc1"
    "table_with_filter|--table measures its own filters|error --table --filter bcc1"
    "zero_points|--points must be between|error --filter bcc1 --resolution 16 --points 0"
    "points_beyond_int|--points expects a whole number from -2147483647 to 2147483647, got '99999999999'|error --filter bcc1 --resolution 16 --points 99999999999"
    "seed_negative|--seed expects a whole number from 0 to 18446744073709551615, got '-1'|error --filter bcc1 --resolution 16 --seed -1"
    "seed_beyond_64_bits|--seed expects a whole number from 0 to 18446744073709551615|error --filter bcc1 --resolution 16 --seed 18446744073709551616"
    "unknown_gradient|unknown gradient 'forward'|error --filter bcc1 --resolution 16 --gradient forward"
    "gradient_piecewise_constant|piecewise constant|error --filter bcc0 --resolution 16 --gradient analytic"
    "small_resolution|resolution 1 is out of range|error --filter bcc1 --resolution 1"
    "reconstruct_no_points|at least one point|reconstruct --filter bcc1 --resolution 16"
    "reconstruct_unknown_gradient|unknown gradient 'forward' \\(expected analytic or central\\)|reconstruct --filter bcc1 --resolution 16 --gradient forward 0,0,0"
    "reconstruct_offset_alone|--offset is the offset of --gradient central|reconstruct --filter bcc1 --resolution 16 --offset 0.1 0,0,0"
    "reconstruct_bad_offset|--offset must be positive|reconstruct --filter bcc1 --resolution 16 --gradient central --offset -0.1 0,0,0"
    "reconstruct_gradient_indicator|use --gradient central|reconstruct --filter cc0 --resolution 16 --gradient analytic 0,0,0"
    "unknown_prefilter|unknown prefilter 'cubic'|error --filter bcc3 --resolution 16 --prefilter cubic"
    "unknown_neighbours|unknown neighbour set 'all'|error --filter bcc1 --resolution 16 --neighbours all"
    "neighbours_precise|--neighbours applies to the device path|reconstruct --filter bcc1 --resolution 16 --precise --neighbours filter 0,0,0"
    "series_without_resolution|a series needs both|error --filter bcc3,cc3 --prefilter quasi"
    "info_missing|'/nonexistent/v.nii': cannot open: No such file or directory|info /nonexistent/v.nii"
    "info_unknown_extension|unknown file type|info ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt"
    "info_raw_size|does not match 10×10×10 voxels of 1 bytes = 1000 bytes|info ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt --dims 10,10,10 --type uint8"
    "info_raw_type|unknown voxel type 'complex'|info x.raw --dims 1,1,1 --type complex"
    "info_raw_no_type|raw input needs --type|info x.raw --dims 1,1,1"
    "info_raw_dims|--dims expects X,Y,Z|info x.raw --dims 1,1 --type uint8"
    "info_raw_zero|0×1×1 are not all positive|info x.raw --dims 0,1,1 --type uint8"
    "info_raw_absurd|exceed the limit of 4096 per axis|info x.raw --dims 8192,1,1 --type uint8"
    "info_raw_endian|--endian expects little or big|info x.raw --dims 1,1,1 --type uint8 --endian middle"
    "info_type_without_dims|--type applies to raw input only|info x.nrrd --type uint8"
    "info_no_file|info needs exactly one input file|info"
    "convert_no_output|convert needs -o OUT.nrrd|convert /usr/share/mricron/templates/ch2.nii.gz"
    "convert_missing_folder|cannot create a temporary file in '/nonexistent'|convert /usr/share/mricron/templates/ch2.nii.gz -o /nonexistent/out.nrrd"
    "spectrum_unknown_filter|unknown filter 'bcc-x'|spectrum --filter bcc-x"
    "spectrum_no_filter|spectrum needs --filter F \\(or --table\\)|spectrum"
    "spectrum_table_with_filter|--table covers every filter|spectrum --table --filter bcc1"
    "spectrum_direction|unknown direction '101' for --profile|spectrum --filter bcc1 --profile 101"
    "spectrum_extent|--extent expects a number greater than 0|spectrum --filter bcc1 --plane --extent -1"
    "repeated_option|option --filter is given more than once|kernel --filter bcc1 --filter bcc3 0,0,0"
    "repeated_flag|option --quiet is given more than once|filters --quiet --quiet"
    "after_double_dash|bad point '--filter'|kernel --filter bcc1 -- --filter"
    "unknown_command|unknown command 'render-all'|render-all")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 pattern)
  list(GET parts 2 arguments)
  separate_arguments(arguments UNIX_COMMAND "${arguments}")
  add_test(NAME cli.fails.${name} COMMAND ${fails} "${pattern}" ${cli} ${arguments})
endforeach()

# bccspline spectrum (docs/frequency-response.md): the JSON keys, the host-only table, and the
# table with the error table's ML rms at its middle resolution (the README's 64³×2 row).
add_test(NAME cli.spectrum.json COMMAND ${expect} --matches "^{\"filter\":\"bcc1\",\"lattice\":\"bcc\",\"smoothing\":0\\.2937[0-9]+,\"postaliasing\":0\\.04166[0-9]+,\"energy\":[0-9.]+,\"total\":0\\.3160174[0-9]+,\"error\":[0-9.e-]+}\n$" -- ${cli} spectrum --filter bcc1 --json)
add_test(NAME cli.spectrum.table COMMAND ${expect} --matches "\\| cc3 \\| cc \\| 6\\.0037e-01 \\| 1\\.9906e-03 \\| 6\\.0236e-01 \\| 0\\.110154 \\|\n$" -- ${cli} spectrum --table --no-error)
add_test(NAME cli.spectrum.table_errors COMMAND ${expect} --matches "\\| bcc1 \\| bcc \\| 2\\.9373e-01 \\| 4\\.1661e-02 \\| [0-9.e+-]+ \\| 0\\.316017 \\| 9\\.[0-9]+e-03 \\| 64³×2 \\|\n" -- ${cli} spectrum --table --quiet)
add_test(NAME cli.spectrum.profile COMMAND ${expect} --matches "^# bcc1 along \\[111\\]: pass band edge at \\|omega\\| = 5\\.44139[0-9]+\n# r/edge \\|omega\\| H\n0 0 1\n1\\.5 8\\.16[0-9]+ [0-9.e-]+\n3 16\\.3[0-9]+ [0-9.e-]+\n$" -- ${cli} spectrum --filter bcc1 --profile 111 --samples 3)

# Volume files: exact info output, NRRD round trip, and no partial output after a failed convert.
add_test(NAME cli.info.colin27 COMMAND ${expect} --matches "lattice: cc\ndims: 181 217 181\nspacing: 1\norigin: 0 0 0\nsamples: 7109137\nmin: 0\nmax: 254\nmean: 44.61177[0-9]*\n$" -- ${cli} info /usr/share/mricron/templates/ch2.nii.gz)
foreach(case info_raw convert_roundtrip no_partial_input no_partial_rename no_partial_write onto_input output_name
        fifo_inputs)
  add_test(NAME cli.volume.${case} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/volume_files.sh ${case} ${cli})
endforeach()

# downsample: the Colin27 brain onto BCC (the output then serves as a BCC input that must be
# refused), and the clear failures of bad options.
set(colin /usr/share/mricron/templates/ch2.nii.gz)
set(colin_bcc ${CMAKE_CURRENT_BINARY_DIR}/colin27_bcc.nrrd)
add_test(NAME cli.downsample.colin27 COMMAND ${expect} --matches "(^|\n)cc 181×217×181 → bcc 90×108×90×2, spacing 1 → 2, " -- ${cli} downsample ${colin} --to bcc -o ${colin_bcc} --quiet)
# The summary line starts a line of stdout; the check reads stderr, then stdout, and on a cold
# PoCL kernel cache the clFFT kernels' compiler prints "N warnings generated." to stderr.
set_tests_properties(cli.downsample.colin27 PROPERTIES FIXTURES_SETUP colin_bcc)
foreach(case
    "bad_to|unknown target lattice --to 'fcc'|downsample ${colin} --to fcc -o out.nrrd"
    "no_to|downsample needs --to bcc or --to cc|downsample ${colin} -o out.nrrd"
    "odd_factor|the factor must be even and at least 2 \\(got 3\\)|downsample ${colin} --to bcc --factor 3 -o out.nrrd"
    "no_output|downsample needs -o OUT.nrrd|downsample ${colin} --to bcc"
    "cc_no_size|downsample --to cc needs --size X,Y,Z|downsample ${colin} --to cc -o out.nrrd"
    "bad_size|bad --size '90,108'|downsample ${colin} --to cc --size 90,108 -o out.nrrd"
    "size_spacing|does not share one spacing|downsample ${colin} --to cc --size 90,90,90 -o out.nrrd"
    "big_factor|factor 128 leaves 1 sample\\(s\\) along x|downsample ${colin} --to bcc --factor 128 -o out.nrrd")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 pattern)
  list(GET parts 2 arguments)
  separate_arguments(arguments UNIX_COMMAND "${arguments}")
  add_test(NAME cli.fails.downsample_${name} COMMAND ${fails} "${pattern}" ${cli} ${arguments})
endforeach()
add_test(NAME cli.fails.downsample_bcc_input
  COMMAND ${fails} "needs a CC volume" ${cli} downsample ${colin_bcc} --to bcc -o out.nrrd)
set_tests_properties(cli.fails.downsample_bcc_input PROPERTIES FIXTURES_REQUIRED colin_bcc)


# bccspline render: images of the requested size and format, and clear failures.
# A raw volume of a single sample (one byte).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/one_sample.raw "A")
set(render_out ${CMAKE_CURRENT_BINARY_DIR}/render)
file(MAKE_DIRECTORY ${render_out})
set(render_ml --signal ml --resolution 16 --filter bcc1 --size 48x32 --quiet)
add_test(NAME cli.render.iso COMMAND ${expect} --matches "ml.png: 48x32 isosurface bcc1, ml 16\\^3x2, [0-9.]+ s, [0-9]+ hits, angular error mean [0-9.]+ deg" -- ${cli} render ${render_ml} -o ${render_out}/ml.png
         --error-image ${render_out}/ml_error.exr --depth-image ${render_out}/ml_depth.exr)
# The exact method: analytic one-pass gradients in the ray caster; the method named in the report.
add_test(NAME cli.render.exact COMMAND ${expect} --matches "32x32 isosurface box-cubic, ml 16\\^3x2, [0-9.]+ s, [1-9][0-9]* hits, angular error mean [0-9.]+ deg.*\\(exact method, " -- ${cli} render --signal ml --resolution 16 --filter box-cubic --size 32
         --method exact --quiet -o ${render_out}/exact.png --error-image ${render_out}/exact_error.png)
add_test(NAME cli.render.exact_dvr_devices_all COMMAND ${expect} --matches "32x32 dvr bcc1, gauss 16\\^3x2.*\\(exact method, [0-9]+ devices" -- ${cli} render --signal gauss --resolution 16 --filter bcc1
         --size 32 --mode dvr --method exact --devices all --quiet -o ${render_out}/exact_dvr.png)
# DVR by default: the exact method where its one-pass gradient measured faster (cc3), jittered;
# elsewhere the table shaded from its gradient volume (bcc3).
add_test(NAME cli.render.dvr_default_jitter COMMAND ${expect} --matches "32x32 dvr cc3, gauss 16\\^3.*\\(exact method" -- ${cli} render --signal gauss --resolution 16 --filter cc3
         --size 32 --mode dvr --jitter 7 --quiet -o ${render_out}/dvr_jitter.png)
add_test(NAME cli.render.dvr_default_gradient_volume COMMAND ${expect} --matches "32x32 dvr bcc3, gauss 16\\^3x2, [0-9.]+ s \\+ [0-9.]+ s gradient volume \\(table method" -- ${cli} render --signal gauss --resolution 16
         --filter bcc3 --size 32 --mode dvr --quiet -o ${render_out}/dvr_gradient_volume.png)
add_test(NAME cli.render.dvr_devices_all COMMAND ${expect} --matches "32x32 dvr bcc1, gauss 16\\^3x2.*devices" -- ${cli} render --signal gauss --resolution 16 --filter bcc1 --size 32
         --mode dvr --transfer ${CMAKE_CURRENT_SOURCE_DIR}/data/golden_dvr.tf --devices all --quiet -o ${render_out}/gauss.exr)
# Analytic gradients from the derivative table: exact for a linear signal, so the error image is black.
add_test(NAME cli.render.analytic_gradient COMMAND ${expect} --matches "isosurface bcc3, linear 8\\^3x2, [0-9.]+ s, [1-9][0-9]* hits, angular error mean 0\\.0[0-9]* deg, p95 0\\.0" -- ${cli} render --signal linear --resolution 8 --filter bcc3 --size 32
         --gradient analytic --quiet -o ${render_out}/analytic.png)
# Interpolating prefilter on the way into the ray caster, on one device and on all of them.
add_test(NAME cli.render.prefilter COMMAND ${expect} --matches "32x32 isosurface bcc3, ml 16\\^3x2" -- ${cli} render --signal ml --resolution 16 --filter bcc3 --size 32
         --prefilter interp --quiet -o ${render_out}/prefiltered.png)
add_test(NAME cli.render.prefilter_devices_all COMMAND ${expect} --matches "32x32 isosurface bcc3, ml 16\\^3x2.*devices" -- ${cli} render --signal ml --resolution 16 --filter bcc3 --size 32
         --prefilter quasi --devices all --quiet -o ${render_out}/prefiltered_all.png)
set(tf_dir ${CMAKE_CURRENT_SOURCE_DIR}/data)
foreach(case
    "no_source|render needs either --signal S --resolution N or --volume FILE|--filter bcc1 -o x.png"
    "no_output|render needs -o IMAGE|--signal ml --resolution 16 --filter bcc1"
    "bad_extension|unknown image extension '.jpg'|--signal ml --resolution 16 --filter bcc1 -o x.jpg"
    "depth_png|depth is float data, written as .exr only|--signal ml --resolution 16 --filter bcc1 -o x.png --depth-image d.png"
    "size_zero|--size expects W or WxH with whole numbers from 1 to 16384, got '0x10'|--signal ml --resolution 16 --filter bcc1 --size 0x10 -o x.png"
    "size_text|--size expects W or WxH.*'64by64'|--signal ml --resolution 16 --filter bcc1 --size 64by64 -o x.png"
    "elevation|camera elevation 95.* is out of range|--signal ml --resolution 16 --filter bcc1 --elevation 95 -o x.png"
    "elevation_vertical|camera elevation 89.9999999° is out of range: it must lie between −89.9° and 89.9°|--signal ml --resolution 16 --filter bcc1 --elevation 89.9999999 -o x.png"
    "volume_one_sample|has 1×1×1 samples: rendering needs at least 2 along each axis|--volume ${CMAKE_CURRENT_BINARY_DIR}/one_sample.raw --dims 1,1,1 --type uint8 --filter cc1 --iso 0.5 -o x.png"
    "distance|--distance expects a finite number, got 'far'|--signal ml --resolution 16 --filter bcc1 --distance far -o x.png"
    "up_parallel|camera up vector .* is parallel to the view direction|--signal ml --resolution 16 --filter bcc1 --position 0,0,5 --up 0,0,1 -o x.png"
    "position_look_at|camera position and look-at point coincide|--signal ml --resolution 16 --filter bcc1 --position 1,1,1 --look-at 1,1,1 -o x.png"
    "position_and_orbit|give one or the other|--signal ml --resolution 16 --filter bcc1 --position 3,0,0 --azimuth 10 -o x.png"
    "bad_position|--position: bad point '3,0'|--signal ml --resolution 16 --filter bcc1 --position 3,0 -o x.png"
    "tiny_step|samples per ray through this volume, more than the 65536 allowed|--signal ml --resolution 16 --filter bcc1 --step 1e-6 -o x.png"
    "projection|--projection expects perspective or orthographic, got 'fisheye'|--signal ml --resolution 16 --filter bcc1 --projection fisheye -o x.png"
    "fov|field of view 0.* must lie strictly between|--signal ml --resolution 16 --filter bcc1 --fov 0 -o x.png"
    "mode|unknown render mode 'mip'|--signal ml --resolution 16 --filter bcc1 --mode mip -o x.png"
    "step|ray step 0 is out of range|--signal ml --resolution 16 --filter bcc1 --step 0 -o x.png"
    "tf_missing|cannot open transfer function file '/nonexistent/tf.txt'|--signal ml --resolution 16 --filter bcc1 --mode dvr --transfer /nonexistent/tf.txt -o x.png"
    "tf_order|point 2: value 0.2 does not increase|--signal ml --resolution 16 --filter bcc1 --mode dvr --transfer ${tf_dir}/bad_order.tf -o x.png"
    "tf_without_dvr|--transfer applies to --mode dvr only|--signal ml --resolution 16 --filter bcc1 --transfer ${tf_dir}/golden_dvr.tf -o x.png"
    "error_image_dvr|--error-image needs --mode iso|--signal ml --resolution 16 --filter bcc1 --mode dvr -o x.png --error-image e.png"
    "devices|--devices expects 'all', got 'gpu'|--signal ml --resolution 16 --filter bcc1 --devices gpu -o x.png"
    "prefilter|unknown prefilter 'spline'|--signal ml --resolution 16 --filter bcc3 --prefilter spline -o x.png"
    "gradient|unknown gradient 'exact' .expected automatic, central, analytic or precomputed.|--signal ml --resolution 16 --filter bcc3 --gradient exact -o x.png"
    "gradient_indicator|bcc0 is an indicator, whose gradient is zero|--signal ml --resolution 16 --filter bcc0 --gradient analytic -o x.png"
    "jitter|--jitter expects a seed, an integer from 0 .no jitter. to 4294967295, got '1.5'|--signal ml --resolution 16 --filter bcc1 --mode dvr --jitter 1.5 -o x.png"
    "jitter_negative|--jitter expects a seed.*got '-3'|--signal ml --resolution 16 --filter bcc1 --mode dvr --jitter -3 -o x.png"
    "method|unknown kernel method 'fast'|--signal ml --resolution 16 --filter bcc1 --method fast -o x.png"
    "method_bcc4|filter bcc4 has no exact method|--signal ml --resolution 16 --filter bcc4 --method exact -o x.png"
    "volume_iso|a volume of data in isosurface mode needs --iso V|--volume /usr/share/mricron/templates/ch2.nii.gz --filter cc1 -o x.png"
    "volume_lattice|bccspline downsample puts CC data on a BCC lattice|--volume /usr/share/mricron/templates/ch2.nii.gz --filter bcc1 --iso 50 -o x.png")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 pattern)
  list(GET parts 2 arguments)
  separate_arguments(arguments UNIX_COMMAND "${arguments}")
  add_test(NAME cli.render.fails.${name} COMMAND ${fails} "${pattern}" ${cli} render ${arguments})
endforeach()

# A render in bands of rows (--band-rows) writes the same files, byte for byte, as in one piece.
foreach(case iso dvr_jitter devices_all)
  add_test(NAME cli.render.bands.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bands.sh ${case} ${cli})
endforeach()
add_test(NAME cli.render.fails.band_rows COMMAND ${fails} "--band-rows 0 is out of range" ${cli} render
         --signal ml --resolution 16 --filter bcc1 --band-rows 0 -o x.png)

# bccspline figures, small: every sheet and the table, without the brain.
add_test(NAME cli.figures.small COMMAND ${expect} --matches "figure4.png, figure5.png, figure_cc.png, table.md, table.json \\(" -- ${cli} figures -o ${render_out}/figures --size 24 --table-size 64
         --points 1000 --no-brain --quiet)
add_test(NAME cli.render.fails.figures_no_output COMMAND ${fails} "figures needs -o DIR" ${cli} figures --size 64)
add_test(NAME cli.render.fails.figures_size COMMAND ${fails} "--size 8 is out of range" ${cli} figures -o x --size 8)
add_test(NAME cli.render.fails.figures_prefilter COMMAND ${fails} "unknown prefilter 'best'" ${cli} figures -o x --prefilter best)

# All outputs or none, no temporary file left (a failure, a signal, a file-size limit; one a
# killed run left is removed by the next), a long name's temporary name within NAME_MAX, two
# outputs never one file.
foreach(case render_failed_output render_same_output long_name figures_write_failure figures_rename_failure interrupted
        figures_interrupted interrupt_ignored killed file_size_limit)
  add_test(NAME cli.outputs.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/outputs.sh ${case} ${cli})
endforeach()

# info reads piece by piece (a 2 GiB file under a 600 MB limit); out of memory says how much.
# Label memory-limit: under AddressSanitizer, whose shadow memory needs terabytes of address
# space, a `ulimit -v` run cannot start, so the sanitizer stage leaves them out.
foreach(case info_raw_sparse info_nrrd_sparse out_of_memory out_of_memory_render render_bands driver_out_of_memory)
  add_test(NAME cli.memory.${case} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/memory.sh ${case} ${cli})
  set_tests_properties(cli.memory.${case} PROPERTIES LABELS memory-limit)
endforeach()

# A render's progress on a terminal, none with --quiet or off a terminal.
add_test(NAME cli.render.progress COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/progress.sh ${cli})

# Every add_test of this folder above: no user table cache (see catch_discover_tests).
get_property(_cli_tests DIRECTORY PROPERTY TESTS)
set_property(TEST ${_cli_tests} APPEND PROPERTY ENVIRONMENT "${BCCSPLINE_TEST_ENVIRONMENT}")
add_subdirectory(install)

# Tiling over two unequal devices (PoCL's pthread and basic drivers side by side).
foreach(mode iso dvr)
  add_test(NAME cli.render.two_devices_${mode} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/two_devices.sh ${cli} ${mode})
  set_tests_properties(cli.render.two_devices_${mode} PROPERTIES
    ENVIRONMENT "TRANSFER_FUNCTION=${CMAKE_CURRENT_SOURCE_DIR}/data/golden_dvr.tf;BCCSPLINE_CACHE_DIR=off")
endforeach()

# A real volume renders with the defaults: the camera frames it (no warning that nothing was
# hit); a camera that misses it is told so on stderr.
add_test(NAME cli.render.brain_framed COMMAND ${expect} --matches "64x64 isosurface box-linear" --not-matching "warning" -- ${cli} render --volume ${colin_bcc} --filter box-linear --iso 70
         --size 64 --quiet -o ${CMAKE_CURRENT_BINARY_DIR}/brain_framed.png)
set_tests_properties(cli.render.brain_framed PROPERTIES FIXTURES_REQUIRED colin_bcc)
add_test(NAME cli.render.brain_missed COMMAND ${expect} --matches "warning: no ray met the isosurface" -- ${cli} render --volume ${colin_bcc} --filter box-linear --iso 70
         --size 32 --distance 5 --quiet -o ${CMAKE_CURRENT_BINARY_DIR}/brain_missed.png)
set_tests_properties(cli.render.brain_missed PROPERTIES FIXTURES_REQUIRED colin_bcc)

# Successful commands leave stderr empty, cold kernel cache included.
add_test(NAME cli.quiet.reconstruct_bcc4 COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/quiet_stderr.sh ${cli}
         reconstruct --signal gauss --resolution 8 --filter bcc4 --table-size 32 0,0,0)
# bcc3's exact programs (cl/exact/, generated) draw "4 warnings generated.".
add_test(NAME cli.quiet.kernel_bcc3_exact COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/quiet_stderr.sh ${cli}
         kernel --filter bcc3 --method exact 0,0,0)
add_test(NAME cli.quiet.downsample COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/quiet_stderr.sh ${cli}
         downsample ${colin} --to bcc --factor 4 -o out.nrrd --quiet)

# reconstruct evaluates a volume file too (the brain on BCC, from the downsample test).
add_test(NAME cli.reconstruct.volume COMMAND ${expect} --matches "^90 108 90 [0-9.]+\n1e\\+09 0 0 [0-9.e+-]+\n$" -- ${cli} reconstruct --volume ${colin_bcc} --filter box-linear
         90,108,90 1e9,0,0)
set_tests_properties(cli.reconstruct.volume PROPERTIES FIXTURES_REQUIRED colin_bcc)
add_test(NAME cli.fails.reconstruct_volume_and_signal COMMAND ${fails} "either --volume FILE or --signal"
         ${cli} reconstruct --volume ${colin_bcc} --signal ml --filter box-linear 0,0,0)

# bcc4 and bcc5 at the default 200 000 points: their gradient kernels once overflowed a PoCL
# worker's stack with the work-groups PoCL chose itself.
foreach(filter bcc4 bcc5)
  add_test(NAME cli.error.${filter} COMMAND ${expect} --matches "\\| ml \\| bcc \\| ${filter} \\| 16³×2 \\|" -- ${cli} error --signal ml --filter ${filter} --resolution 16 --quiet)
endforeach()

# --table-method is a common option: render takes it too.
add_test(NAME cli.render.table_method COMMAND ${expect} --matches "16x16 isosurface bcc1" -- ${cli} render --signal ml --resolution 8 --filter bcc1 --size 16
         --table-method fft --table-size 32 --quiet -o ${CMAKE_CURRENT_BINARY_DIR}/table_method.png)

# Points far outside the volume (and outside the kernel's support) keep their meaning.
add_test(NAME cli.far_points COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/far_points.sh ${cli})
add_test(NAME cli.reconstruct.prefilter_faces COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/prefilter_faces.sh ${cli}
         ${CMAKE_CURRENT_BINARY_DIR}/prefilter_faces)

# reconstruct --gradient: ∇f̃ by either method, and central differences as the values' quotients.
add_test(NAME cli.reconstruct.gradient COMMAND ${expect} --matches "ok: gradient columns" -- bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/gradient_columns.sh ${cli})

# "--" ends the options; what follows are operands.
add_test(NAME cli.kernel.double_dash COMMAND ${expect} --matches "^0 0 0 1\n-0.5 0.5 0.5 0\n$" -- ${cli} kernel --filter bcc1 -- 0,0,0 -0.5,0.5,0.5)

# `bccspline <command> --help` prints that command's usage and succeeds.
add_test(NAME cli.help.render COMMAND ${expect} --matches "^usage:\n  bccspline render .*--error-image" -- ${cli} render --help)
# The exact method's filters, from the library (wrapped as the help's lines fall).
add_test(NAME cli.help.exact_filters COMMAND ${expect} --matches "no table, for\\s+bcc0,\\s+bcc1,\\s+bcc2,\\s+bcc3,\\s+box-linear,\\s+box-cubic,\\s+cc0,\\s+cc1,\\s+cc2,\\s+cc3\n" -- ${cli} kernel --help)
# docs/cli.md's table lists every command's declared options, each described in the docs; the
# check fails where the table falls behind.
add_test(NAME cli.help.options_documented COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/options_documented.sh ${cli}
         ${PROJECT_SOURCE_DIR}/docs)
add_test(NAME cli.help.options_documented_fails COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/options_documented_fails.sh ${cli}
         ${PROJECT_SOURCE_DIR}/docs)
# Every option a --help lists is taken, and the usage lines name only those.
add_test(NAME cli.help.options_accepted COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/options_accepted.sh ${cli})
add_test(NAME cli.help.overview COMMAND ${expect} --matches "bccspline <command> --help.*\n  downsample IN --to bcc" -- ${cli} --help)

# scripts/exact: the exact piecewise forms regenerated and compared byte for byte with the
# committed pieces and cl/exact/ (bcc2 written again from its pieces), then checked exactly
# (known values, symmetries, partition of unity, integral, continuity, the headers compiled).
# bcc3's checks need python-flint: scripts/build.sh installs it into build/exact-venv/ and passes
# that Python as Python3_EXECUTABLE.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME exact.generator COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/exact/check.py --quick)
  # Label generator: pure Python, which the sanitizer stage has nothing to instrument in. The
  # longest test of the suite (about 2 min, bcc3's re-derived cells): a high COST makes ctest -j
  # start it first, beside the others, instead of last and alone.
  set_tests_properties(exact.generator PROPERTIES TIMEOUT 900 PASS_REGULAR_EXPRESSION "all checks passed"
                       LABELS generator COST 1000)
  # docs/benchmarks.md: every measured table as scripts/bench_tables.py writes it from the
  # committed bench JSON (docs/bench-*.json). Label docs: no compiled code.
  add_test(NAME docs.bench_tables COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/bench_tables.py --check)
  set_tests_properties(docs.bench_tables PROPERTIES LABELS docs)
endif()

# The README's C++ example is examples/cpp/reconstruct.cpp, which install.examples builds and runs.
add_test(NAME docs.readme_example COMMAND bash -c
  "diff <(sed -n '/^```cpp$/,/^```$/p' '${PROJECT_SOURCE_DIR}/README.md' | sed '1d;/^```$/,$d') '${PROJECT_SOURCE_DIR}/examples/cpp/reconstruct.cpp'")
set_tests_properties(docs.readme_example PROPERTIES LABELS docs)

# The shared libraries export their public API only (symbols are hidden by default).
if(BUILD_SHARED_LIBS)
  add_test(NAME symbols.core COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.sh
           $<TARGET_FILE:bccspline> "bccspline::reference::" "ErrorFigures|contact_sheet" "[Ss]ignal" "angular_error|ErrorStatistics")
  add_test(NAME symbols.study COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.sh $<TARGET_FILE:bccspline_study>)
endif()

# Label long: the slowest whole-command runs, which the sanitizer stage leaves out (their code
# paths run under it in the unit tests and the shorter CLI tests).
# cli.calibrate times what the Catch2 case "measuring the methods on this device …" times.
set_tests_properties(cli.quiet.downsample cli.outputs.render_failed_output cli.outputs.figures_rename_failure
                     cli.figures.small cli.calibrate PROPERTIES LABELS long)
