# A user's own table (issue 15): ten objects, none of them among the 41 built-in ones, written
# as a user would, by name (and a few looks). Nothing else is written about them: their
# knowledge is derived from WordNet and the embeddings (grounding/knowledge.py).
- name: keys
  colour: silver
  size: small
- name: reading glasses
  colour: black
  size: small
- name: phone charger
  colour: white
  size: small
- name: notebook
  colour: blue
- name: stapler
  colour: black
- name: tissues
  colour: white
  size: large
- name: candle
  colour: ivory
  shape: cylinder
- name: headphones
- name: wallet
  colour: brown
  size: small
- name: lip balm
  shape: cylinder
  size: small
