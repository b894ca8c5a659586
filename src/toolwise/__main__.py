"""Run the ``toolwise`` command as ``python -m toolwise``."""

from toolwise.cli import main

raise SystemExit(main())
