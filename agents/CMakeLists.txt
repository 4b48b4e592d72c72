# agents: see DESIGN.md. Each subfolder adds its own library.
