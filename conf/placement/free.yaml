# Placement policy 'free' (thesis 6.4); see torchgrow/placement.py.
name: free
