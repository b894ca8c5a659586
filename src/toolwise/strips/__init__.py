"""The STRIPS box: action models, domains, problems, grounding, and PDDL in and out."""
