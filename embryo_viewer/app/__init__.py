"""The desktop app (PySide6 + pyvistaqt): the only package that imports Qt.

- :mod:`state`: the app state model (project, morphs, t, method) with Qt signals;
- :mod:`worker`: building the morphs (fitting, harmonic maps) in a worker thread;
- :mod:`panes`: one VTK pane per mesh (source, intermediate, target);
- :mod:`fig4_dock`: the Fig. 4 rate plot, drawn by :func:`embryo_viewer.figures.plot_rates`;
- :mod:`main_window`: the window that puts them together.
"""
