"""``python -m embryo_viewer`` is the ``embryo-viewer`` command."""

from embryo_viewer.cli import main

raise SystemExit(main())
