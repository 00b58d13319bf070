"""Documentation sections (measurement model, coefficient tables, stand requirements)."""
