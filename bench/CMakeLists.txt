# Benchmarks: see bench/README or the top-level README.
