"""The Study dock: many variants of the open scene (:mod:`raums_gui.studies`), run here or on a
Dask cluster, watched live, and the drives they call for applied to the scene.

- :mod:`.dock` — :class:`~.dock.StudyPanel`, the dock's widget: spec, where to run, catalog, run/cancel;
- :mod:`.spec_editor` — the varied paths, mode, samples, seed; :mod:`.vary_menu` — "Vary in Study…"
  in the fields' context menus;
- :mod:`.variants_model`, :mod:`.plots`, :mod:`.selection_view` — the variants table, the plots,
  the drive choice with Apply;
- :mod:`.worker` — the study as a job of :mod:`raums_gui.app.threads`.
"""
