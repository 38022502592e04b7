# Benchmarks against the peers (filled by the bench work).
