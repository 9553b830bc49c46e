"""Synthetic models bundled with embryo-viewer (synthetic, not medical data)."""
