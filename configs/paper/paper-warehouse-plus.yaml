# paper-warehouse.yaml with fhhf_plus in place of fhhf: the same instances and run count.
include: [paper-warehouse.yaml, paper-plus-common.yaml]
name: paper-warehouse-plus
