# gaze-validate: conformance checks of a plugin file (see docs/plugin-guide.md).
