# Every subcommand and example under CTest, error paths included.
set(BRACE_EXE $<TARGET_FILE:brace>)
set(CHECK ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
set(IN ${CMAKE_CURRENT_SOURCE_DIR}/inputs)
set(EX ${PROJECT_SOURCE_DIR}/examples)
set(WORK ${CMAKE_CURRENT_BINARY_DIR}/work)

function(brace_cli_test name code regex)
  string(REPLACE ";" "\\;" regex_escaped "${regex}")
  add_test(NAME cli.${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=${ARGN}" -DCODE=${code} "-DREGEX=${regex_escaped}" -DWORKDIR=${WORK}
                   -P ${CHECK})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli)
endfunction()

brace_cli_test(version 0 "brace 0\\.1\\.0" ${BRACE_EXE} --version)
brace_cli_test(help 0 "Subcommands:" ${BRACE_EXE} --help)
foreach(sub run check static modes buckling vlm unsteady)
  brace_cli_test(help_${sub} 0 "Usage:" ${BRACE_EXE} ${sub} --help)
endforeach()
brace_cli_test(no_subcommand 1 "subcommand" ${BRACE_EXE})
brace_cli_test(unknown_option 1 "" ${BRACE_EXE} modes ${IN}/tapered_cantilever.yaml --frobnicate)
brace_cli_test(missing_file 1 "does not exist|File does not exist" ${BRACE_EXE} check no_such_model.yaml)

# the main job on the built-in reference case and on the example file
brace_cli_test(run_builtin 0 "strut-braced wing reference analysis.*strut force.*with the strut force P = [0-9.e+]+ N \\(215387 lbf\\) at 1 g: engagement gap [0-9.e+-]+ m, implied slack load factor [0-9.e+-]+.*with P Kg: .*(PK flutter \\(hard\\) [0-9.]+ m/s|no hard PK flutter up to [0-9.]+ m/s).*results written to builtin-results/: results\\.json spanload\\.csv wing_internal_forces\\.csv flutter\\.json modes\\.vtk modes_preloaded\\.vtk flutter_summary\\.csv" ${BRACE_EXE} run -o builtin-results)
# a strut-force target that is not a force is an error naming the option, before any computation
brace_cli_test(run_strut_force_target_not_a_force 2 "--strut-force-target.*unit 'm' is a length but this key expects a force"
               ${BRACE_EXE} run --strut-force-target "12 m" -o run-bad-target)
# brace run on a strut-braced-wing configuration file (io/yaml/sbw_yaml.hpp), and its errors
if(EXISTS ${PROJECT_SOURCE_DIR}/src/io/yaml/sbw_yaml.cpp)
  brace_cli_test(run_sbw_yaml 0 "strut-braced wing reference analysis.*with P Kg: .*(PK flutter \\(hard\\) [0-9.]+ m/s|no hard PK flutter up to [0-9.]+ m/s).*results written to sbw-yaml-results/"
                 ${BRACE_EXE} run ${EX}/strut_braced_wing.yaml -o sbw-yaml-results)
  brace_cli_test(error_sbw_bad_key 2 "sbw_bad_key\\.yaml:4:.*span_fractoin.*did you mean 'span_fraction'"
                 ${BRACE_EXE} run ${IN}/sbw_bad_key.yaml -o sbw-bad)
endif()
brace_cli_test(run_example 0 "with K - P Kg" ${BRACE_EXE} run ${EX}/strut_braced_wing_frame.yaml -o example-results)
brace_cli_test(check_example 0 "valid\\. 24 nodes, 23 beam elements in 4 members" ${BRACE_EXE} check ${EX}/strut_braced_wing_frame.yaml)

# analyses, with their files
brace_cli_test(static_tapered 0 "max \\|translation\\| = 1\\.65586235[56]" ${BRACE_EXE} static ${IN}/tapered_cantilever.yaml --json static.json --csv static.csv)
brace_cli_test(modes_example 0 "mode 10" ${BRACE_EXE} modes ${EX}/strut_braced_wing_frame.yaml -n 10 --preload "1g lift" --json modes.json --csv modes.csv)
brace_cli_test(buckling_example 0 "load factor 21\\.6" ${BRACE_EXE} buckling ${EX}/strut_braced_wing_frame.yaml --json buckling.json)
brace_cli_test(buckling_standard 0 "load factor" ${BRACE_EXE} buckling ${EX}/strut_braced_wing_frame.yaml --form standard)

# bad input: exit code 2 and a message naming file, line and key
brace_cli_test(error_unknown_key 2 "unknown_key\\.yaml:9:.*unknown key 'EI_z', did you mean 'EI_zz'" ${BRACE_EXE} check ${IN}/unknown_key.yaml)
brace_cli_test(error_missing_node 2 "missing_node\\.yaml:6:.*node 7 is not defined" ${BRACE_EXE} check ${IN}/missing_node.yaml)
brace_cli_test(error_zero_length 2 "element 1.*zero length" ${BRACE_EXE} check ${IN}/zero_length.yaml)
brace_cli_test(error_negative_ei 2 "negative_ei\\.yaml:10:.*member .beam., element 1.*EI_zz\\(x\\) must be > 0" ${BRACE_EXE} check ${IN}/negative_ei.yaml)
brace_cli_test(error_wrong_unit 2 "wrong_unit\\.yaml:9:.*psi" ${BRACE_EXE} check ${IN}/wrong_unit.yaml)
# a numerical outcome: static solve of an unsupported model is a status (exit 4), not a crash
brace_cli_test(status_unsupported 4 "singular.*rigid-body motion" ${BRACE_EXE} static ${IN}/unsupported.yaml)
# free-free modes are legitimate: six rigid-body modes reported as such
brace_cli_test(modes_free_free 0 "rigid body" ${BRACE_EXE} modes ${IN}/unsupported.yaml -n 8)

# steady aerodynamics
brace_cli_test(vlm_avl 0 "CL 0\\.24324.*CDi 0\\.00244[89].*Cm -0\\.0225[12].*mesh\\.vtk" ${BRACE_EXE} vlm ${EX}/avl_tapered_wing.yaml -o vlm-results)
brace_cli_test(error_vlm_no_aero 2 "no .aerodynamics. section" ${BRACE_EXE} vlm ${IN}/tapered_cantilever.yaml)
brace_cli_test(error_vlm_bad_surface 2 "bad_surface\\.yaml:.*chord must be > 0.*lies outside its surface" ${BRACE_EXE} vlm ${IN}/bad_surface.yaml)
brace_cli_test(error_vlm_unknown_key 2 "unknown key 'spanwize', did you mean 'spanwise'" ${BRACE_EXE} vlm ${IN}/bad_aero_key.yaml)

# unsteady aerodynamics: AIC and GAF sets
brace_cli_test(unsteady_example 0 "k 1: success.*pitch +CL \\+3\\.50[0-9]+ \\+5\\.63[0-9]+i.*results written to unsteady-results/: unsteady\\.json panels\\.csv aic/aic_k000\\.npy pressure_k000\\.vtk"
               ${BRACE_EXE} unsteady ${EX}/rectangular_wing_unsteady.yaml -o unsteady-results)
# strip theory on an AR-8 rectangle: CL = 2 pi at k = 0, Theodorsen's 3.993677 + 1.563096i at k = 0.5 (pitch about mid-chord)
brace_cli_test(unsteady_strip_csv 0 "k 0: success.*pitch +CL \\+6\\.283185.*k 0\\.5: success.*pitch +CL \\+3\\.993677 \\+1\\.563096i.*aic/aic_k001\\.csv"
               ${BRACE_EXE} unsteady ${IN}/unsteady_strip.yaml -o unsteady-strip --format csv --no-vtk)
brace_cli_test(unsteady_progress 0 "brace unsteady: k 2/2 = 0\\.5: 12 x 12 matrix" ${BRACE_EXE} unsteady ${IN}/unsteady_strip.yaml -o unsteady-strip2 --format none)
# the seed's methods (aero/seed_doublet_lattice.hpp, aero/doublet_point.hpp): at k = 0 the seed DLM
# and the DHM are the vortex lattice (C_L 4.919231, the classic DLM's on this mesh); the k = 0.5
# values and the DPM's (not the VLM at k = 0 by design) are change detectors
brace_cli_test(unsteady_seed_dlm 0 "unsteady aerodynamics \\(seed_dlm\\).*k 0: success.*pitch +CL \\+4\\.919231.*k 0\\.5: success.*pitch +CL \\+3\\.4797[0-9]+ \\+2\\.6140[0-9]+i"
               ${BRACE_EXE} unsteady ${IN}/unsteady_seed_dlm.yaml -o unsteady-seed-dlm --format none --no-vtk)
brace_cli_test(unsteady_dhm 0 "unsteady aerodynamics \\(dhm\\).*k 0: success.*pitch +CL \\+4\\.919231.*k 0\\.5: success.*pitch +CL \\+3\\.4777[0-9]+ \\+2\\.6587[0-9]+i"
               ${BRACE_EXE} unsteady ${IN}/unsteady_dhm.yaml -o unsteady-dhm --format none --no-vtk)
brace_cli_test(unsteady_dpm 0 "unsteady aerodynamics \\(dpm\\).*k 0: success.*pitch +CL \\+4\\.5977[0-9]+.*k 0\\.5: success.*pitch +CL \\+3\\.3660[0-9]+ \\+2\\.2028[0-9]+i.*unsteady\\.json"
               ${BRACE_EXE} unsteady ${IN}/unsteady_dpm.yaml -o unsteady-dpm --format npy --no-vtk)
brace_cli_test(error_unsteady_method 2 "unsteady_bad_method\\.yaml:13:.*unsteady\\.method: method must be dlm, dlm_quartic, strip, seed_dlm, dhm or dpm, got 'dmp', did you mean 'dpm'"
               ${BRACE_EXE} unsteady ${IN}/unsteady_bad_method.yaml -o bad_error_unsteady_method)
brace_cli_test(error_unsteady_negative_k 2 "unsteady_negative_k\\.yaml:13:.*reduced_frequencies\\[1\\].*must be >= 0.*got -0\\.5" ${BRACE_EXE} unsteady ${IN}/unsteady_negative_k.yaml -o bad_error_unsteady_negative_k)
brace_cli_test(error_unsteady_mach 2 "unsteady_mach\\.yaml:13:.*unsteady\\.mach: mach must be in \\[0, 1\\).*got 1" ${BRACE_EXE} unsteady ${IN}/unsteady_mach.yaml -o bad_error_unsteady_mach)
brace_cli_test(error_unsteady_unknown_key 2 "unsteady_unknown_key\\.yaml:14:.*unknown key 'amplitde', did you mean 'amplitude'" ${BRACE_EXE} unsteady ${IN}/unsteady_unknown_key.yaml -o bad_error_unsteady_unknown_key)
brace_cli_test(error_unsteady_zero_area 2 "unsteady_zero_area\\.yaml:4:.*sections 2-3: have no span between them" ${BRACE_EXE} unsteady ${IN}/unsteady_zero_area.yaml -o bad_error_unsteady_zero_area)
brace_cli_test(error_unsteady_missing 2 "no 'unsteady' subsection" ${BRACE_EXE} unsteady ${IN}/unsteady_missing.yaml -o bad_error_unsteady_missing)
brace_cli_test(error_unsteady_no_aero 2 "no .aerodynamics. section" ${BRACE_EXE} unsteady ${IN}/tapered_cantilever.yaml)
brace_cli_test(error_unsteady_format 1 "format" ${BRACE_EXE} unsteady ${EX}/rectangular_wing_unsteady.yaml --format hdf5)

# flutter (brace flutter): the example, the files it writes, the statuses and every input error
brace_cli_test(help_flutter 0 "Usage:.*--no-plots" ${BRACE_EXE} flutter --help)
brace_cli_test(flutter_example 0 "PK: flutter on branch 2 at V = 155\\.57[0-9]* m/s \\(EAS 155\\.57[0-9]* m/s\\), f = 11\\.15[0-9]* Hz.*K: flutter on branch 2 at V = 155\\.5[0-9]* m/s.*results written to flutter-results/: flutter\\.json mode_pk_M0_sea_level_1_structure\\.vtk mode_pk_M0_sea_level_1_aero\\.vtk vg_pk_M0_sea_level\\.csv vf_pk_M0_sea_level\\.csv"
               ${BRACE_EXE} flutter ${EX}/typical_wing_flutter.yaml -o flutter-results)
set_tests_properties(cli.flutter_example PROPERTIES FIXTURES_SETUP flutter_results)
brace_cli_test(flutter_example_vg 0 "^velocity_m_s,eas_m_s,density_kg_m3,g_branch1,g_branch2" ${CMAKE_COMMAND} -E cat flutter-results/vg_pk_M0_sea_level.csv)
brace_cli_test(flutter_example_vf 0 "^reduced_frequency,velocity_m_s_branch1,f_hz_branch1" ${CMAKE_COMMAND} -E cat flutter-results/vf_k_M0_sea_level.csv)
# issue 19 item 7: a complete results folder has manifest.json, written last, listing every file
# with its size and SHA-256; an interrupted run (killed by timeout after 1 s of a ~20 s run)
# leaves no manifest, not even the stale one of an earlier run (brace run takes far more than 1 s;
# when it no longer does, kill a longer job here)
brace_cli_test(flutter_example_manifest 0 "\"brace_manifest\": 1.*\"complete\": true.*\"name\": \"flutter\.json\",.*\"sha256\": \"[0-9a-f]+\""
               ${CMAKE_COMMAND} -E cat flutter-results/manifest.json)
set_tests_properties(cli.flutter_example_manifest PROPERTIES FIXTURES_REQUIRED flutter_results)
brace_cli_test(run_interrupted_setup 0 "stale manifest" sh -c "mkdir -p run-interrupted && echo '{\"brace_manifest\": 1, \"complete\": true}' > run-interrupted/manifest.json && echo stale manifest")
brace_cli_test(run_interrupted 124 "brace: model" timeout 1 ${BRACE_EXE} run -o run-interrupted)
brace_cli_test(run_interrupted_no_manifest 1 "run-interrupted/manifest\.json" ${CMAKE_COMMAND} -E cat run-interrupted/manifest.json)
set_tests_properties(cli.run_interrupted PROPERTIES DEPENDS cli.run_interrupted_setup)
set_tests_properties(cli.run_interrupted_no_manifest PROPERTIES DEPENDS cli.run_interrupted)
brace_cli_test(flutter_example_json 0 "\"kind\": \"flutter\".*\"sha256\": \"[0-9a-f]+\".*\"version\"" ${CMAKE_COMMAND} -E cat flutter-results/flutter.json)
brace_cli_test(flutter_example_vtk 0 "POINTS 21 double.*LINES 20 60.*VECTORS displacement_re double.*VECTORS displacement_im double" ${CMAKE_COMMAND} -E cat flutter-results/mode_pk_M0_sea_level_1_structure.vtk)
brace_cli_test(flutter_example_aero_vtk 0 "SCALARS h_re double.*SCALARS h_im double" ${CMAKE_COMMAND} -E cat flutter-results/mode_pk_M0_sea_level_1_aero.vtk)
set_tests_properties(cli.flutter_example_vg cli.flutter_example_vf cli.flutter_example_json cli.flutter_example_vtk
                     cli.flutter_example_aero_vtk PROPERTIES FIXTURES_REQUIRED flutter_results)
# Goland (1945) with strip theory, as he computed it: the value quoted for it is ~137 m/s, 70 rad/s
brace_cli_test(flutter_goland_strip 0 "PK: flutter on branch 2 at V = 136\\.[0-9]+ m/s.*\\(69\\.[0-9]+ rad/s\\).*V_D = 25[0-9]\\.[0-9]+ m/s|V_D = 25[0-9]\\.[0-9]+ m/s.*PK: flutter on branch 2 at V = 136\\.[0-9]+ m/s.*\\(69\\.[0-9]+ rad/s\\)"
               ${BRACE_EXE} flutter ${IN}/flutter_goland_strip.yaml -o flutter-strip --no-plots --no-vtk)
brace_cli_test(flutter_progress 0 "brace flutter: modes: 4 by.*brace flutter: M 0: 7 AIC matrices \\(40 x 40\\).*brace flutter: \\[1/1\\] 'sea level' pk"
               ${BRACE_EXE} flutter ${IN}/flutter_goland_coarse.yaml -o flutter-coarse --no-plots)
brace_cli_test(flutter_matched 0 "matched point, M 0\\.45 at 41 altitudes.*PK: flutter on branch 2 at V = 15[0-9.]+ m/s.*ISA altitude"
               ${BRACE_EXE} flutter ${IN}/flutter_matched.yaml -o flutter-matched --no-plots --no-vtk)
brace_cli_test(flutter_points 0 "modes \\(flutter_points\\.csv\\): 1: 4 Hz; 2: 9 Hz.*PK: flutter on branch 2 at V = 52\\.[0-9]+ m/s.*p \\(Roger RFA\\): flutter on branch 2.*mode_pk_M0_sea_level_1_points\\.vtk"
               ${BRACE_EXE} flutter ${IN}/flutter_points.yaml -o flutter-points --no-plots)
# no crossing in range: status no_solution, exit 6, the least-damped branch named
brace_cli_test(flutter_no_crossing 6 "no flutter or divergence crossing in range; least damped: branch [0-9]+, g = -[0-9.e-]+ at V = [0-9.]+ m/s \\[no_solution\\]"
               ${BRACE_EXE} flutter ${IN}/flutter_no_crossing.yaml -o flutter-none --no-plots)
brace_cli_test(error_flutter_velocities 2 "flutter_velocities\\.yaml:39:[0-9]+: aeroelastic\\.flutter\\[0\\]\\.velocities\\[2\\]: velocities must increase strictly: entry 2 \\(90 m/s\\) follows 100 m/s"
               ${BRACE_EXE} flutter ${IN}/flutter_velocities.yaml -o bad_error_flutter_velocities)
brace_cli_test(error_flutter_too_many_modes 2 "flutter_too_many_modes\\.yaml:40:[0-9]+: aeroelastic\\.flutter\\[0\\]\\.n_modes: n_modes = 6 branches requested but the flutter model has 4 modes"
               ${BRACE_EXE} flutter ${IN}/flutter_too_many_modes.yaml -o bad_error_flutter_too_many_modes)
brace_cli_test(error_flutter_use_mode 2 "flutter_use_mode\\.yaml:27:[0-9]+: aeroelastic\\.modes\\.use\\[2\\]: mode 7 requested but 4 modes are computed"
               ${BRACE_EXE} flutter ${IN}/flutter_use_mode.yaml -o bad_error_flutter_use_mode)
brace_cli_test(error_flutter_structure_modes 2 "flutter_structure_modes\\.yaml:27:[0-9]+: aeroelastic\\.modes: modes: 200 modes requested but the structure gives 60"
               ${BRACE_EXE} flutter ${IN}/flutter_structure_modes.yaml -o bad_error_flutter_structure_modes)
brace_cli_test(error_flutter_negative_k 2 "flutter_negative_k\\.yaml:34:[0-9]+: aeroelastic\\.gaf\\.reduced_frequencies\\[2\\]: a reduced frequency must be >= 0.*got -0\\.2"
               ${BRACE_EXE} flutter ${IN}/flutter_negative_k.yaml -o bad_error_flutter_negative_k)
brace_cli_test(error_flutter_mach 2 "flutter_mach\\.yaml:33:[0-9]+: aeroelastic\\.gaf\\.mach_numbers\\[0\\]: mach must be in \\[0, 1\\).*got 1"
               ${BRACE_EXE} flutter ${IN}/flutter_mach.yaml -o bad_error_flutter_mach)
brace_cli_test(error_flutter_condition_mach 2 "flutter_condition_mach\\.yaml:38:[0-9]+: aeroelastic\\.flutter\\[0\\]\\.mach: mach 0\\.5 has no aerodynamic table: gaf\\.mach_numbers lists 0"
               ${BRACE_EXE} flutter ${IN}/flutter_condition_mach.yaml -o bad_error_flutter_condition_mach)
brace_cli_test(error_flutter_spline_coverage 2 "flutter_spline_coverage\\.yaml:27:[0-9]+: aeroelastic\\.splines: box 28 \\(surface 'wing', strip 7, chordwise 0\\).* and 7 more are covered by no spline"
               ${BRACE_EXE} flutter ${IN}/flutter_spline_coverage.yaml -o bad_error_flutter_spline_coverage)
brace_cli_test(error_flutter_unknown_member 2 "flutter_unknown_member\\.yaml:29:[0-9]+: aeroelastic\\.splines\\[0\\]: spline 'wing': member 'wings' is not a member of the structure \\(the members: wing\\)"
               ${BRACE_EXE} flutter ${IN}/flutter_unknown_member.yaml -o bad_error_flutter_unknown_member)
brace_cli_test(error_flutter_unknown_key 2 "flutter_unknown_key\\.yaml:39:[0-9]+: aeroelastic\\.flutter\\[0\\]\\.velocites: unknown key 'velocites', did you mean 'velocities'"
               ${BRACE_EXE} flutter ${IN}/flutter_unknown_key.yaml -o bad_error_flutter_unknown_key)
# issue 19 item 1: a free-free YAML model is refused with its rigid-body modes named (it used to
# report "flutter" of a rigid-body root at f = 3.8e-11 Hz), and no result files are written
brace_cli_test(error_flutter_free_free 2 "6 of the 10 modes are rigid-body modes \\(mode\\(s\\) 1, 2, 3, 4, 5, 6.*no supports \\(free-free\\)"
               ${BRACE_EXE} flutter ${IN}/goland_free_free.yaml -o bad_error_flutter_free_free)
brace_cli_test(error_flutter_free_free_no_files 1 "bad_error_flutter_free_free"
               ${CMAKE_COMMAND} -E cat bad_error_flutter_free_free/flutter.json)
set_tests_properties(cli.error_flutter_free_free_no_files PROPERTIES DEPENDS cli.error_flutter_free_free)
# issue 19 item 2: a spline that moves none of its boxes is an input error naming it
brace_cli_test(error_flutter_spline_no_motion 2 "goland_spline_no_motion\\.yaml:[0-9]+:[0-9]+: aeroelastic\\.splines\\[0\\]: spline 'wing' moves none of its boxes"
               ${BRACE_EXE} flutter ${IN}/goland_spline_no_motion.yaml -o bad_error_flutter_spline_no_motion)
brace_cli_test(error_flutter_no_section 2 "no 'aeroelastic' section" ${BRACE_EXE} flutter ${EX}/rectangular_wing_unsteady.yaml -o bad_error_flutter_no_section)

# Output locations that cannot be written are refused before any computation, exit 8 (issue 19
# item 5: the whole computation ran, then "internal error: filesystem error", exit 10).
brace_cli_test(output_error_proc 8 "output error: brace run: cannot write results to /proc/brace-cannot-write: cannot create a folder in /proc"
               ${BRACE_EXE} run -o /proc/brace-cannot-write)
brace_cli_test(output_error_file 8 "output error: brace flutter: cannot write results to .*CMakeLists\\.txt: it is a file, not a folder"
               ${BRACE_EXE} flutter ${EX}/typical_wing_flutter.yaml -o ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
brace_cli_test(output_error_json 8 "output error: brace nastran: cannot write results to /proc/x: cannot create a folder in /proc"
               ${BRACE_EXE} nastran ${EX}/nastran/small_wing.bdf --json /proc/x/small_wing.json --no-plots)

# brace nastran: the example deck, its JSON, and the refusals
brace_cli_test(nastran_example 0 "R E A L   E I G E N V A L U E S.*FLUTTER  SUMMARY.*flutter +point +3 +V = 177\\.[0-9]+"
               ${BRACE_EXE} nastran ${EX}/nastran/small_wing.bdf --json nastran-results/small_wing.json --no-plots)
set_tests_properties(cli.nastran_example PROPERTIES FIXTURES_SETUP nastran_results)
brace_cli_test(nastran_example_json 0 "\"crossings\": \\[.*\"kind\": \"divergence\".*\"generalized_mass\".*\"sha256\": \"[0-9a-f]+\""
               ${CMAKE_COMMAND} -E cat nastran-results/small_wing.json)
set_tests_properties(cli.nastran_example_json PROPERTIES FIXTURES_REQUIRED nastran_results)
# Every method of aero/unsteady_method.hpp's table reaches a deck by its name, with no code of
# its own in the NASTRAN driver: strip theory (one registration row) on the deck's CAERO1 strips.
brace_cli_test(nastran_example_strip 0 "aerodynamics strip.*R E A L   E I G E N V A L U E S.*FLUTTER  SUMMARY"
               ${BRACE_EXE} nastran ${EX}/nastran/small_wing.bdf --aero strip --json nastran-results/small_wing_strip.json
               --no-plots)
brace_cli_test(nastran_bad_aero 1 "--aero: dmp not in \\{dlm,dlm_quartic,strip,seed_dlm,dhm,dpm\\}"
               ${BRACE_EXE} nastran ${EX}/nastran/small_wing.bdf --aero dmp --no-plots)
brace_cli_test(nastran_export 0 "wrote nastran-results/qhh\\.op4 \\(6 matrices\\).*wrote nastran-results/modes\\.pch \\(6 eigenvectors\\)|wrote nastran-results/modes\\.pch \\(6 eigenvectors\\).*wrote nastran-results/qhh\\.op4 \\(6 matrices\\)"
               ${BRACE_EXE} nastran ${EX}/nastran/small_wing.bdf --quiet --no-plots --op4 nastran-results/qhh.op4
               --punch-modes nastran-results/modes.pch)
brace_cli_test(error_nastran_unsupported_solution 2 "SOL 144: solution 'static aeroelasticity' is not supported by brace nastran"
               ${BRACE_EXE} nastran ${IN}/nastran_sol144.bdf --no-plots)
brace_cli_test(error_nastran_unknown_card 2 "nastran_unknown_card\\.bdf:21: CBARR 5: card CBARR is not supported \\(did you mean CBAR\\?\\)"
               ${BRACE_EXE} nastran ${IN}/nastran_unknown_card.bdf --no-plots)
brace_cli_test(help_nastran 0 "Usage:.*--json.*--modes.*--op4" ${BRACE_EXE} nastran --help)
# brace export-nastran: the reference case as a deck, run back by brace nastran
brace_cli_test(export_nastran 0 "wrote nastran-results/sbw\\.bdf \\(SOL 103, 24 grids, 23 bars/beams"
               ${BRACE_EXE} export-nastran ${EX}/strut_braced_wing_frame.yaml nastran-results/sbw.bdf)
set_tests_properties(cli.export_nastran PROPERTIES FIXTURES_SETUP nastran_export)
brace_cli_test(export_nastran_runs 0 "E I G E N V A L U E S.*2\\.361970E\\+00"
               ${BRACE_EXE} nastran nastran-results/sbw.bdf --no-plots)
set_tests_properties(cli.export_nastran_runs PROPERTIES FIXTURES_REQUIRED nastran_export)
brace_cli_test(error_export_nastran_missing 1 "File does not exist" ${BRACE_EXE} export-nastran ${IN}/no_such.yaml out.bdf)
# brace sbw: the strut-braced wing reference analysis on the built-in aircraft
brace_cli_test(sbw_reference 0 "strut force [0-9.e+]+ N.*with P Kg: .*(PK flutter \\(hard\\) [0-9.]+ m/s|no hard PK flutter up to [0-9.]+ m/s).*without P Kg: .*(PK flutter \\(hard\\) [0-9.]+ m/s|no hard PK flutter up to [0-9.]+ m/s).*cantilever"
               ${BRACE_EXE} sbw --json sbw-results/sbw.json)

# brace envelope: the flutter boundary against FAR 25.629 (two altitudes, zero fuel) and its errors
if(EXISTS ${PROJECT_SOURCE_DIR}/apps/brace/cmd_envelope.cpp)
  brace_cli_test(envelope_two_altitudes 0 "minimum margins:.*with P Kg, zero fuel.*cantilever, zero fuel.*results written to envelope-results/: envelope\\.json envelope\\.csv"
                 ${BRACE_EXE} envelope --altitudes 0 20000 --fuel 0 -o envelope-results --no-plots)
  brace_cli_test(error_envelope_altitudes 2 "must increase strictly" ${BRACE_EXE} envelope --altitudes 10000 0 -o envelope-bad)
  # The seed's Fig. 5.9 from its example file, as a user runs it (about 3 min on 2 cores):
  # 17 junction positions 0.2 .. 1.0 with and without P Kg, the table and the figure.
  brace_cli_test(study_example_junction_sweep 0 "17 of 17 points finished.*0 failed.*results written to study-junction-sweep/: table\\.csv table\\.json journal\\.jsonl response_surfaces\\.json flutter_vs_strut_junction_span_fraction\\.png"
                 ${BRACE_EXE} study ${EX}/studies/junction_sweep.yaml -o study-junction-sweep --threads 2 --quiet
                 --overwrite)
  set_tests_properties(cli.study_example_junction_sweep PROPERTIES LABELS "cli;example" TIMEOUT 1200
                       FIXTURES_SETUP study_junction_sweep)
  # issue 19 item 6: a re-run without --restart into a folder with a journal is refused (it was
  # truncated silently, losing the finished points), and the journal is untouched
  brace_cli_test(study_rerun_refused 2 "journal\\.jsonl holds the journal of an earlier run.*--restart resumes it, --overwrite discards it"
                 ${BRACE_EXE} study ${EX}/studies/junction_sweep.yaml -o study-junction-sweep --quiet)
  brace_cli_test(study_rerun_kept_the_journal 0 "\"index\": ?16[,}]"
                 ${CMAKE_COMMAND} -E cat study-junction-sweep/journal.jsonl)
  # brace calibrate (issue "the strut-braced wing answer"): a small fit, and its bad inputs
  brace_cli_test(calibrate_small 0
                 "calibration: success.*wing\\.skin_scale +1 +1\\.17.*with_pkg\\.f3 +3\\.6 .*results written to calibrate-small/: calibration\\.json calibrated\\.yaml"
                 ${BRACE_EXE} calibrate ${CMAKE_CURRENT_SOURCE_DIR}/inputs/calibrate_small.yaml -o calibrate-small --quiet)
  brace_cli_test(calibrate_flutter_target_refused 2
                 "calibrate_flutter_target\\.yaml:6.*'with_pkg\\.flutter_speed' is an aeroelastic answer: never a calibration target"
                 ${BRACE_EXE} calibrate ${CMAKE_CURRENT_SOURCE_DIR}/inputs/calibrate_flutter_target.yaml -o calibrate-bad --quiet)
  brace_cli_test(calibrate_bad_parameters 2
                 "calibrate_unknown_parameter\\.yaml:4.*unknown study parameter 'wing\\.skin_scael' \\(did you mean 'wing\\.skin_scale'\\?\\).*calibrate_unknown_parameter\\.yaml:5.*bounds: lower must be < upper"
                 ${BRACE_EXE} calibrate ${CMAKE_CURRENT_SOURCE_DIR}/inputs/calibrate_unknown_parameter.yaml -o calibrate-bad --quiet)
  set_tests_properties(cli.study_rerun_refused PROPERTIES FIXTURES_REQUIRED study_junction_sweep)
  set_tests_properties(cli.study_rerun_kept_the_journal PROPERTIES FIXTURES_REQUIRED study_junction_sweep
                       DEPENDS cli.study_rerun_refused)
endif()
