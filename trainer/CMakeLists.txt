# atm_policy (trainer/policy/, headers atc/policy/): what the service needs to use a policy.
add_subdirectory(policy)

# Training code (not needed by the service): the reward, the learner's numerics.
add_library(atm_training STATIC)
target_include_directories(atm_training PUBLIC include)
target_compile_features(atm_training PUBLIC cxx_std_20)
target_link_libraries(atm_training PUBLIC atm_policy PRIVATE atc_warnings)
target_sources(atm_training PRIVATE
  src/reward.cpp
  src/optimisation.cpp
  src/replay_buffer.cpp)

# The training configuration: the reference profile overlaid by a TOML file, on a key table.
target_sources(atm_training PRIVATE src/training_config.cpp)
target_link_libraries(atm_training PRIVATE atm_common tomlplusplus::tomlplusplus Threads::Threads)

# The decision process on the simulator.
target_sources(atm_training PRIVATE
  src/conflict_environment.cpp
  src/scenario_pool.cpp)

# The learner: prioritised replay and the DQN loop.
target_sources(atm_training PRIVATE
  src/prioritized_replay.cpp
  src/dqn_learner.cpp)

# Evaluation: the deciders (model and baselines) and the report.
target_sources(atm_training PRIVATE
  src/baselines.cpp
  src/evaluation.cpp)

# Start-state labels: every action's outcome from each scenario's start, and their file.
target_sources(atm_training PRIVATE src/start_labels.cpp src/start_label_learner.cpp)

# atc-eval: evaluates a policy or a baseline on scenarios (thin main over atm_training).
atc_program(atc-eval SOURCES app/eval_main.cpp app/eval_run.cpp app/pool_options.cpp
  LINK atm_training nlohmann_json::nlohmann_json)

# atc-label: labels a pool's start states (thin main over atm_training).
atc_program(atc-label SOURCES app/label_main.cpp app/pool_options.cpp LINK atm_training nlohmann_json::nlohmann_json)

# atc-train: trains a policy (thin main; the run in train_run.cpp, the log, curves and plots in
# training_outputs.cpp).
atc_program(atc-train
  SOURCES app/train_main.cpp app/train_run.cpp app/supervised_run.cpp app/training_outputs.cpp
  LINK atm_training nlohmann_json::nlohmann_json)
