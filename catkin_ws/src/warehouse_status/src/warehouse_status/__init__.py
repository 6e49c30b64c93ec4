"""warehouse_status's offline side: a recorded run's figures and plots (see scripts/analyze_bag)."""
