"""Step 1 of the method: the basic deformations (polar affine, twist, bend) with their one
forward model and closed-form inverses, their fit to landmark pairs in every order, and
the fast evaluator of W'(t).
"""
