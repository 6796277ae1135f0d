# Placement policy 'front' (thesis 6.4); see torchgrow/placement.py.
name: front
