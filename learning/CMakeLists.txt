# The RL kit: environments, Q-learning, the exploration rules, Om detectors,
# the Dyna model. It links core alone: an include of mapping, planning or
# navigation here is a link error (and tests/layering fails on it).
add_library(volohm_learning
  agent.cc
  agent_factory.cc
  dyna_model.cc
  frozen_lake.cc
  frozen_lake_values.cc
  local_volitional_rule.cc
  maze_env.cc
  maze_env_3d.cc
  page_hinkley.cc
  ph_reset_rule.cc
  q_learner.cc
  simple_rules.cc
  sutton_barto.cc
  vdbe_rule.cc
  vec_frozen_lake.cc
  volitional_rule.cc)
target_link_libraries(volohm_learning PUBLIC volohm_core)
