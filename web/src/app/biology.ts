// One sentence of biology per kind of object the lab's card shows, by display name (the scenes'
// microscope.names, docs/lab.md); sizes and speeds are cited in docs/lab.md.

const ABOUT: readonly [RegExp, string][] = [
  [
    /neutrophil/i,
    'A white blood cell, the body’s most common first responder: it crawls toward the chemicals bacteria give off and swallows them (phagocytosis).',
  ],
  [/red blood cell/i, 'A disc without a nucleus, thinner in the middle than at the rim, packed with haemoglobin that carries oxygen.'],
  [/^platelet/i, 'A fragment of a large bone-marrow cell; platelets stick together to plug a damaged blood vessel.'],
  [/bacteri/i, 'A single-celled prokaryote about 1 × 2 µm; here an agar pellet stands in for it until bacteria of their own exist.'],
  [/amoeba proteus/i, 'A giant freshwater amoeba that crawls on pseudopodia and engulfs algae, bacteria and smaller protists in food vacuoles.'],
  [/paramecium/i, 'A ciliate: thousands of beating cilia drive it through the water, and food is swept into its oral groove.'],
  [/alga/i, 'A single green alga that makes its food by photosynthesis, and is food for amoebae and ciliates.'],
  [/amoeboid/i, 'A cell that moves by pushing its membrane forward and letting its cytoplasm flow after it, as amoebae and white blood cells do.'],
  [/agar/i, 'A small bead of agar gel: food for the game, not a living thing.'],
];

export function aboutObject(name: string): string {
  for (const [re, text] of ABOUT) if (re.test(name)) return text;
  return '';
}
