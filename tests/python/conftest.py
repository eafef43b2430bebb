"""pytest configuration for the FMPy validation scripts."""
