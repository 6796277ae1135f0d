# McCulloch-Pitts threshold unit (thesis 8.2, Fig. 8-7): only weights evolve.
name: mp
