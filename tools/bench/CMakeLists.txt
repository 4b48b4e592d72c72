# Google Benchmark executables, one per subject (see tools/bench.sh).
