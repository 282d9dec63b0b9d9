add_library(volohm_learning
  agent.cc
  agent_config_json.cc
  agent_factory.cc
  dyna_model.cc
  frozen_lake.cc
  frozen_lake_values.cc
  internal/agent_config_keys.cc
  local_volitional_rule.cc
  nav_config.cc
  nav_experiment.cc
  nav_scenario.cc
  nav_world.cc
  page_hinkley.cc
  ph_reset_rule.cc
  q_learner.cc
  replicate_config.cc
  replicate_experiment.cc
  replicate_options.cc
  replicate_summary.cc
  simple_rules.cc
  subgoal_nav_env.cc
  value_prior.cc
  vdbe_rule.cc
  volitional_rule.cc)
target_link_libraries(volohm_learning
  PUBLIC volohm_planning volohm_mapping volohm_core
  PRIVATE yaml-cpp Threads::Threads)
