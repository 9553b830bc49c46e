"""The desktop app's views: Qt widgets (PySide6), VTK panes (pyvistaqt), their
controllers and worker threads. They watch the document
(:mod:`embryo_viewer.app.document`) and call its methods; they compute no geometry.
:mod:`main_window` puts them together; :mod:`run` starts the app.
"""
