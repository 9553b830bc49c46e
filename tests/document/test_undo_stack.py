"""The app's Qt-free undo stack and events (embryo_viewer.app.document.events)."""

from __future__ import annotations

import pytest

from embryo_viewer.app.document.events import Command, Event, UndoStack


class Append(Command):
    def __init__(self, log: list[str], item: str) -> None:
        super().__init__(f"append {item}")
        self.log, self.item = log, item

    def redo(self) -> None:
        self.log.append(self.item)

    def undo(self) -> None:
        assert self.log.pop() == self.item


def test_an_event_calls_its_slots_in_order_until_disconnected() -> None:
    seen: list[tuple[str, int]] = []
    ev = Event()

    def first(v: int) -> None:
        seen.append(("first", v))

    ev.connect(first)
    ev.connect(lambda v: seen.append(("second", v)))
    ev.emit(1)
    ev.disconnect(first)
    ev.emit(2)
    assert seen == [("first", 1), ("second", 1), ("second", 2)]
    with pytest.raises(ValueError):
        ev.disconnect(first)


def test_push_undo_redo_and_the_texts() -> None:
    log: list[str] = []
    stack = UndoStack()
    indices: list[int] = []
    stack.index_changed.connect(indices.append)
    stack.push(Append(log, "a"))
    stack.push(Append(log, "b"))
    assert log == ["a", "b"] and stack.index() == 2 and stack.count() == 2
    assert stack.undo_text() == "append b" and stack.redo_text() == ""
    stack.undo()
    assert log == ["a"] and stack.redo_text() == "append b" and stack.can_redo()
    stack.redo()
    assert log == ["a", "b"]
    stack.undo()
    stack.undo()
    stack.undo()  # nothing left: no change, no event
    assert log == [] and not stack.can_undo() and stack.undo_text() == ""
    assert indices == [1, 2, 1, 2, 1, 0]


def test_a_push_drops_what_was_undone() -> None:
    log: list[str] = []
    stack = UndoStack()
    stack.push(Append(log, "a"))
    stack.push(Append(log, "b"))
    stack.undo()
    stack.push(Append(log, "c"))
    assert log == ["a", "c"] and stack.count() == 2
    stack.redo()  # nothing to redo: b is gone
    assert log == ["a", "c"]


def test_the_clean_state_is_the_one_saved() -> None:
    log: list[str] = []
    stack = UndoStack()
    changes: list[bool] = []
    stack.clean_changed.connect(changes.append)
    assert stack.is_clean()
    stack.push(Append(log, "a"))
    assert not stack.is_clean()
    stack.set_clean()  # saved with "a"
    stack.push(Append(log, "b"))
    stack.undo()
    assert stack.is_clean()  # back to what is saved
    stack.undo()
    assert not stack.is_clean()
    stack.push(Append(log, "c"))  # the saved state ("a") can no longer be reached
    stack.undo()
    stack.redo()
    assert not stack.is_clean()
    stack.clear()
    assert stack.is_clean() and stack.count() == 0
    assert changes == [False, True, False, True, False, True]
