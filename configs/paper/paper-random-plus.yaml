# paper-random.yaml with fhhf_plus in place of fhhf: the same instances and run count.
include: [paper-random.yaml, paper-plus-common.yaml]
name: paper-random-plus
