"""Command line, scenarios, recordings, figures and benchmarks."""
