# kjosim_ui: Qt Widgets + Qt Charts over the engine (filled in by the GUI issue).
