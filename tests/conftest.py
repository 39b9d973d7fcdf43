import os
import sys

# Let the tests import their shared helpers (reference.py) by name.
sys.path.insert(0, os.path.dirname(__file__))
