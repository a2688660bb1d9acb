# thom_core: the mathematics. No MPI, no HDF5, no I/O.
add_library(thom_core STATIC
  arith/decimal.cpp
  arith/param_form.cpp
  arith/root_trig.cpp
  arith/sincos.cpp
  trig/harmonics.cpp
  trig/trig_bundle.cpp
  trig/trig_poly.cpp
  model/kinematic_map.cpp
  newton/interval_newton.cpp
  systems/ball_system.cpp
  systems/cusp_system.cpp
  systems/map_readings.cpp
  systems/pair_system.cpp
  search/ball_domain.cpp
  search/case_analysis.cpp
  search/case_systems.cpp
  search/cusp_search.cpp
  search/cusp_continuation.cpp
  search/sub_cell.cpp
  search/swept.cpp
  search/internal_motion.cpp
  search/joint_domain.cpp
  search/line_roots.cpp
  search/continuation_branch.cpp
  search/node_search.cpp
  search/node_continuation.cpp
  search/pair_search.cpp
  search/pair_test.cpp
  search/singular_cover.cpp
  search/smear_direction.cpp
  search/resolve.cpp
  search/sweep.cpp
  collision/spec.cpp
  collision/chain_motion.cpp
  collision/pair_test.cpp
  collision/det_sign.cpp
  collision/paving.cpp
  collision/collision_analysis.cpp
  collision/posture_graph.cpp
  collision/accessibility.cpp
  collision/posture_change.cpp
  collision/injectivity.cpp
  collision/collision_report.cpp
)
target_include_directories(thom_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(thom_core PUBLIC Eigen3::Eigen Boost::headers)
