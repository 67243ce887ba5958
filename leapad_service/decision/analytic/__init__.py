"""The Analytic Process (System II): a traffic-rule reasoner or an LLM, behind one agent."""
