"""toolwise: a simulated mobile robot that learns to use objects as tools.

The package follows the architecture of Brown & Sammut (2007): one
subpackage per box of the architecture (see ``docs/architecture.md``).
Importing ``toolwise`` itself is cheap and pulls in no subpackage.
"""

__version__ = "0.1.0"
