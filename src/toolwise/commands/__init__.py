"""Command implementations behind ``toolwise``; each module is imported only when its command runs."""
