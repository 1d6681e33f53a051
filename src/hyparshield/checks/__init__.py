"""Engineering checks on the structure's and the fluid's results: uplift (study, query, force polygon), the
member design and its optimisation, and the storm-surge statistics."""
