# benches added below
