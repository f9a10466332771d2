"""Automated tuning: operating points, the paper's linear model, gain design, schedule-file rewriting, the report."""
