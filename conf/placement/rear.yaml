# Placement policy 'rear' (thesis 6.4); see torchgrow/placement.py.
name: rear
