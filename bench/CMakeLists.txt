# Benchmark executables: they print tables of figures; they are not tests (shared machines are
# noisy). Run them from a Release build: build/default/bench/<name>.
foreach(name fractional_bench closed_loop_bench csv_bench)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE kjosim_engine kjosim_warnings)
endforeach()
