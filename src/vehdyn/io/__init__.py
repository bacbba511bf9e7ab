"""Edge layer: file formats (YAML configs, result files, output folders)."""
