# Words people use for the perceived attributes of table-top objects: the data that
# corpora/tools/make_attributes.py writes training references from (corpora/attributes/README.md).
# The agent is never told what a word means: grounding/attributes.py learns each word's meaning
# as a logistic regression over words x perceived features (Matuszek et al., Eq. 8) from the
# generated references. Adding a synonym here and running `handover train` teaches it.
#
# Keys are attribute values as the catalog (corpora/objects.yaml) or the scene geometry has them.
# `adj` words modify a head ("the crimson one"), `noun` words are a head themselves ("the parcel").
# Left and right are the ROBOT's: left = the robot's left (+y), as a person standing behind the
# robot and looking over the table sees it; front = near the robot, back = the far end.

colour:                 # catalog colour names
  red: [red, crimson, scarlet, cherry]
  orange: [orange, amber, apricot]
  yellow: [yellow, golden, lemon, mustard]
  green: [green, emerald, olive, lime]
  cyan: [cyan, turquoise, teal, aqua]
  blue: [blue, navy, azure, cobalt]
  purple: [purple, violet, lilac, plum]
  pink: [pink, rosy, salmon, magenta]
  brown: [brown, chocolate, tan, chestnut]
  black: [black, dark, ebony, coal-black]
  white: [white, ivory, cream, snowy]
  grey: [grey, gray, ashen, slate]
  silver: [silver, silvery, metallic, steel]
  beige: [beige, sandy, khaki, biscuit]

size:                   # the largest / smallest box volume in the scene
  big: [big, large, huge, biggest, largest, bigger, larger, giant, massive, chunky]
  small: [small, little, tiny, smallest, tiniest, smaller, mini, teeny, wee, miniature]
  long: [long, longest, lengthy, longer, elongated]      # the longest side
  tall: [tall, tallest, high, taller, towering]          # the highest top

shape:                  # catalog proxy shapes
  box:
    adj: [boxy, rectangular, square, cuboid, blocky, angular]
    noun: [box, parcel, package, brick, block, carton]
  sphere:
    adj: [round, spherical, globular, orb-like]
    noun: [sphere, globe, orb, bauble]
  cylinder:
    adj: [cylindrical, tubular, can-shaped, barrel-shaped]
    noun: [cylinder, tube, tin, canister, drum]
  capsule:
    adj: [pill-shaped, stick-like, rod-shaped, rounded-off]
    noun: [stick, rod, capsule, baton]

position:               # where on the table, from the robot's side
  left:
    adj: [leftmost, far-left]
    place: [left, left side, left end, left edge]
  right:
    adj: [rightmost, far-right]
    place: [right, right side, right end, right edge]
  middle:
    adj: [middle, central, centre, center]
    place: [middle, centre, center]
  front:
    adj: [front, frontmost, foremost]
    place: [front, near side, near end, front edge]
  back:
    adj: [back, rear, rearmost, hindmost]
    place: [back, far side, far end, back edge]

relation:               # the target's place relative to a landmark (an object or a person)
  near: [next to, beside, near, by, close to, closest to, nearest to, nearest, right by, alongside,
         near to, closest, right next to]
  left_of: [to the left of, left of, on the left of, leftward of]
  right_of: [to the right of, right of, on the right of, rightward of]

# Landmark people: "me" is the speaker, "you" the robot, a name that user.
speaker_words: [me, myself]
robot_words: [you, yourself, the robot]

# Category words: single-word hypernyms from the catalog a reference may combine an attribute
# with ("the yellow fruit"); the language ranker, not this file, decides what they mean.
categories: [fruit, food, vegetable, snack, dessert, toy, animal, pet, container, bag, accessory,
             cutlery, utensil, tableware, device, equipment]
