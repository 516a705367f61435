# The robot against the paper's tables and against a second formulation by virtual work.
gfo_test(test_robot_apr20 robot_apr20_test.cpp robot_apr20_virtual_work.cpp
  robot_apr20_virtual_work_test.cpp LINK Eigen3::Eigen)
gfo_test(test_problem_registry registry_test.cpp)
gfo_test(test_classic classic_test.cpp)
# COCO's and IOHexperimenter's values for BBOB, committed with their provenance (README.md there).
gfo_test(test_bbob bbob_test.cpp)
target_compile_definitions(test_bbob PRIVATE GFO_BBOB_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/bbob")
