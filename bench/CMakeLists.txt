# Benches: Google Benchmark micro-benchmarks of the model, and paired search measurements.
# Run the whole suite with bench/run.sh (2 cores, well under 10 minutes).
find_package(benchmark REQUIRED)

add_executable(staralgo_model_bench model_bench.cpp)
target_link_libraries(staralgo_model_bench PRIVATE staralgo::staralgo benchmark::benchmark staralgo_warnings)
target_compile_definitions(staralgo_model_bench PRIVATE STARALGO_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

add_executable(staralgo_search_bench search_bench.cpp)
target_link_libraries(staralgo_search_bench PRIVATE staralgo::staralgo fmt::fmt staralgo_warnings)
target_compile_definitions(staralgo_search_bench PRIVATE STARALGO_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
