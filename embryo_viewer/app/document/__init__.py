"""The document: the project being edited and how it is shown, without Qt or VTK.

:mod:`state` (the project, its morphs, t, the method; every edit through its undo
stack), :mod:`edits` (the undoable commands), :mod:`events` (what views watch),
:mod:`view_state` (compare mode, the strip, the colouring), :mod:`tools` (the tools'
strokes), :mod:`chain_time` (a chain's time), :mod:`measures`, :mod:`recent` (recent
files) and :mod:`summaries`. Views (:mod:`embryo_viewer.app.qt`) watch its events and
call its methods; it never imports them. Its tests run without a display.
"""
