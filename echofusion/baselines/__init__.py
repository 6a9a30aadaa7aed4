"""Baselines a user would otherwise pick, measured beside EchoFusion in the benchmarks."""
