"""Morphs shared outside the app: glTF 2.0 animations (:mod:`.gltf`) sampled along W(t)
(:mod:`.sampling`) and laid out on one clock (:mod:`.scene`), and a one-file offline web
player that plays them in a browser (:mod:`.player`)."""
