"""Scene understanding: from sensor reports to critical objects, their attributes, text and caption."""
