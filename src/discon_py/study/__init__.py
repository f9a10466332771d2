"""The paper's controller study: variants, runner, executors, metrics, report."""
