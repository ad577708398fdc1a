"""The desktop application (the only Qt code of raums_gui)."""
