"""Paired WC-MPS / interFoam studies: runs, cache, comparison, reports, stability maps, claims.

Run with the Debian interpreter (/usr/bin/python3: numpy, matplotlib); the entry points are
scripts/study, scripts/stability, scripts/claims and scripts/quickstart.
"""
