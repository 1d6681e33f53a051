"""The application: the main job's pipeline (with its FEM stage), the validation studies and their figures,
and the HTML report. It may import every layer below it; nothing below imports it."""
