"""Command implementations behind ``toolwise``.

Each module is imported only when its command runs.
"""
