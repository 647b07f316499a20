# atm_policy: the inference side of the policy, all the service needs to use one (namespace
# atc::policy, headers atc/policy/): the action table, the state encoders (the paper's grid and the
# relative one), their Q-networks, the model file, the policy that ties them together, and the search for a
# resolution (one command per aircraft; atc-eval's baseline and atc-advisor's search).
add_library(atm_policy STATIC
  src/action_table.cpp
  src/dense_layer.cpp
  src/grid_encoder.cpp
  src/relative_encoder.cpp
  src/state_encoder.cpp
  src/checksums.cpp
  src/model_file.cpp
  src/q_network.cpp
  src/set_q_network.cpp
  src/q_function.cpp
  src/policy.cpp
  src/resolution_search.cpp)
target_include_directories(atm_policy PUBLIC include)
target_compile_features(atm_policy PUBLIC cxx_std_20)
target_link_libraries(atm_policy PUBLIC atm_sim Eigen3::Eigen nlohmann_json::nlohmann_json
                      PRIVATE atc_warnings)
