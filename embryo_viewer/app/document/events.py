"""Events and an undo stack without Qt, for the app's document model.

:class:`Event` is a list of callbacks called in order of connection, in the emitting
thread (what a Qt signal between objects of one thread does). :class:`UndoStack`
keeps :class:`Command` objects as Qt's ``QUndoStack`` does: ``push`` runs a command
and drops what was undone before it; the clean index marks the state last saved.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

__all__ = ["Command", "Event", "UndoStack"]


class Event:
    """Callbacks to call with the event's arguments."""

    def __init__(self) -> None:
        self._slots: list[Callable[..., Any]] = []

    def connect(self, slot: Callable[..., Any]) -> None:
        self._slots.append(slot)

    def disconnect(self, slot: Callable[..., Any]) -> None:
        """Remove ``slot`` (its first connection); ValueError when it is not connected."""
        self._slots.remove(slot)

    def emit(self, *args: Any) -> None:
        for slot in list(self._slots):
            slot(*args)


class Command:
    """One undoable edit: ``redo`` makes it, ``undo`` takes it back; ``text`` names it
    in the Edit menu."""

    def __init__(self, text: str) -> None:
        self._text = text

    def text(self) -> str:
        return self._text

    def redo(self) -> None:
        raise NotImplementedError

    def undo(self) -> None:
        raise NotImplementedError


class UndoStack:
    """Commands done and undone, and the index of the state last saved.

    Events:
        index_changed(int): a push, undo, redo or clear moved the index.
        clean_changed(bool): the stack became clean or left it.
    """

    def __init__(self) -> None:
        self._commands: list[Command] = []
        self._index = 0
        self._clean: int | None = 0  # None: the saved state cannot be reached any more
        self.index_changed = Event()
        self.clean_changed = Event()

    def index(self) -> int:
        """The number of commands done (the next redo is ``commands[index]``)."""
        return self._index

    def count(self) -> int:
        return len(self._commands)

    def is_clean(self) -> bool:
        return self._clean == self._index

    def can_undo(self) -> bool:
        return self._index > 0

    def can_redo(self) -> bool:
        return self._index < len(self._commands)

    def undo_text(self) -> str:
        return self._commands[self._index - 1].text() if self.can_undo() else ""

    def redo_text(self) -> str:
        return self._commands[self._index].text() if self.can_redo() else ""

    def _moved(self, was_clean: bool) -> None:
        self.index_changed.emit(self._index)
        if self.is_clean() != was_clean:
            self.clean_changed.emit(self.is_clean())

    def push(self, command: Command) -> None:
        """Do ``command`` and put it on top (the commands undone before are dropped)."""
        was_clean = self.is_clean()
        command.redo()
        del self._commands[self._index :]
        if self._clean is not None and self._clean > self._index:
            self._clean = None
        self._commands.append(command)
        self._index += 1
        self._moved(was_clean)

    def undo(self) -> None:
        if self.can_undo():
            was_clean = self.is_clean()
            self._index -= 1
            self._commands[self._index].undo()
            self._moved(was_clean)

    def redo(self) -> None:
        if self.can_redo():
            was_clean = self.is_clean()
            self._commands[self._index].redo()
            self._index += 1
            self._moved(was_clean)

    def set_clean(self) -> None:
        """The state now is the one saved."""
        was_clean = self.is_clean()
        self._clean = self._index
        if not was_clean:
            self.clean_changed.emit(True)

    def clear(self) -> None:
        """Forget every command; the state now is clean."""
        was_clean = self.is_clean()
        self._commands.clear()
        self._index = 0
        self._clean = 0
        self._moved(was_clean)
