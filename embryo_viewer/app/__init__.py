"""The desktop app: :mod:`~embryo_viewer.app.document` (the project being edited, its
view state, tools, undo and events, without Qt) and :mod:`~embryo_viewer.app.qt` (the
widgets, panes, controllers and workers that watch and call it)."""
