"""File formats: meshes, projects, atomic saving."""
