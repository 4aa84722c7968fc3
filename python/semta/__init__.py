"""semta, the radar simulation and processing engine, from Python.

semta.plot draws the figures of run and campaign directories (the code behind
`semta plot`). Importing semta imports nothing beyond the standard library;
each subpackage is imported by name.
"""
