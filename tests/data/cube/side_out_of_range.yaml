region: paper_head
side_m: 1e9
