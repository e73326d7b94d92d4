"""lockplan"""
