# paper-random-quick.yaml with fhhf_plus in place of fhhf: the same instances and run count.
include: [paper-random-quick.yaml, paper-plus-common.yaml]
name: paper-random-quick-plus
