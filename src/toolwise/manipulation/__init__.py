"""The Manipulation Learner: how a held tool moves an object (the paper's section 6.2)."""
