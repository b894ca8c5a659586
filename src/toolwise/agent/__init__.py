"""The agent: the architecture wired together, and its knowledge base."""
