"""Pictures of executions: the exact scene (scene), PNG/SVG/GIF (drawing), HTML (html_view), and
the entry point of ``verify show`` (show). Imports the model and claims wings.
"""
