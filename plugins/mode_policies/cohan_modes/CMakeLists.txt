hanav_plugin(cohan_modes
  SOURCES cohan_modes_policy.cpp cohan_modes_params.cpp human_states.cpp stuck_backoff.cpp
  ENTRY plugin.cpp
  LIBRARIES hanav_mode_policy_common
  TESTS test/states_visibility_test.cpp test/stuck_backoff_test.cpp test/modes_allowed_test.cpp
        test/modes_bad_input_test.cpp test/modes_closed_loop_test.cpp test/modes_allocation_test.cpp
        ../common/test/allocation_counter.cpp)
