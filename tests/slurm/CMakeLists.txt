# Sweeps on Slurm. The submission pieces are unit-tested without a cluster (the experiments library); the script
# test starts a real one-node cluster (scripts/slurm-cluster) and needs root and the slurm-wlm/munge packages.
infosearch_add_qtest(slurm_test_slurm_submission SOURCES test_slurm_submission.cpp
  LIBS infosearch::experiments nlohmann_json::nlohmann_json LABELS slurm)
infosearch_add_qtest(slurm_test_slurm_jobs_file SOURCES test_slurm_jobs_file.cpp
  LIBS infosearch::experiments nlohmann_json::nlohmann_json LABELS slurm)

add_test(NAME slurm_test_sweep_on_cluster
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_sweep_on_cluster.sh $<TARGET_FILE:infosearch-cli>
          ${PROJECT_SOURCE_DIR}/scripts/slurm-cluster)
set_tests_properties(slurm_test_sweep_on_cluster PROPERTIES LABELS slurm TIMEOUT 300)
infosearch_set_test_cost(slurm_test_sweep_on_cluster)
