"""Benchmarks for jumplab: ``python -m benchmarks [NAME ...]`` prints one table per module."""
