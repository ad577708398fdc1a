"""Analysis views of the application: one base view, one module per view, their controller and the run history."""
