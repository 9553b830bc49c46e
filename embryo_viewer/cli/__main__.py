"""``python -m embryo_viewer.cli``: the command line (the app's video export runs it)."""

from embryo_viewer.cli import main

raise SystemExit(main())
