"""Robot descriptions: the model, the YAML loader, the built-in robots."""
