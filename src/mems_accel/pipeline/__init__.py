"""The workflow: project paths, the step registry, config, notebook runner, results, report."""
