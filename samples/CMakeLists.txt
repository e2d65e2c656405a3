# Sample programs and the sample-level generator. samples/levels/*.glb are committed outputs of
# navbake_levelgen (regenerate: see README "Sample levels").
