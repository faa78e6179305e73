# benchmarks (not tests)
