# benchmarks added with the benchmark suites
